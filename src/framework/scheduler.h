// Scheduler (Basilisk's SimModel / SysProcess / SysModelTask), integer nanoseconds throughout.
//
// A task ticks at t_k = firstStart + k * period (k = 0, 1, ...; exact integer arithmetic, no
// accumulation). At a tick its models run UpdateState(t_k) by model priority, higher first, ties
// in the order they were added. Tasks due at the same time run by process priority (higher
// first; ties: order of CreateNewProcess), then by task priority within the process (higher
// first; ties: order of addTask). Between different times, earlier ticks always run first.
//
// InitializeSimulation: calls Reset(0) on every model in that execution order and rewinds every
// task to k = 0 (time 0). ExecuteSimulation runs, in time order, every tick not yet run whose
// time is <= the configured stop time (a stop time between ticks runs the ticks before it and
// none after; a tick exactly at the stop time runs), then sets the current time to the stop
// time. Executing again with a later stop time S2 after S1 runs exactly the ticks with
// S1 < t <= S2. A stop time before the current time throws. After any structural change
// (new process, task or model) or an error thrown by a model, InitializeSimulation must be
// called again before ExecuteSimulation.
// ExecuteSimulation(poll) calls poll between ticks, every kStopPollTicks tick times; when it
// returns true the run stops there: interrupted() is true, currentNanos() is the time of the
// last tick run (every task due then has run) and a later ExecuteSimulation goes on from there.
// Models are held by raw pointer: they must outlive the Simulation (or its last execution).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/sys_model.h"

namespace gimbalkit {

class Simulation;

class SysModelTask {
 public:
  SysModelTask(Simulation* sim, std::string name, uint64_t periodNanos, uint64_t firstStartNanos);
  SysModelTask(const SysModelTask&) = delete;
  SysModelTask& operator=(const SysModelTask&) = delete;

  //! Adds model, run at each tick before every model of lower priority (Basilisk's AddNewObject).
  void AddNewObject(SysModel* model, int32_t priority = -1);

  const std::string& name() const { return name_; }
  uint64_t periodNanos() const { return period_; }
  uint64_t firstStartNanos() const { return firstStart_; }
  //! [ns] time of the next tick to run (meaningless once hasNextTick() is false).
  uint64_t nextTickNanos() const { return next_; }
  //! False once the next tick would not fit in uint64_t.
  bool hasNextTick() const { return !done_; }
  //! Number of ticks run since InitializeSimulation.
  uint64_t ticksRun() const { return done_ ? k_ + 1 : k_; }
  //! Number of ticks not run yet at times <= stopNanos.
  uint64_t ticksUntil(uint64_t stopNanos) const;
  const std::vector<SysModel*>& models() const { return models_; }
  const std::vector<int32_t>& modelPriorities() const { return priorities_; }

 private:
  friend class Simulation;
  friend class SysProcess;
  void rewind();
  void runTick();  // runs every model at next_, then advances

  Simulation* sim_{nullptr};
  std::string name_{};
  uint64_t period_{0};
  uint64_t firstStart_{0};
  uint64_t lastK_{0};  // largest k with firstStart + k * period <= 2^64 - 1
  uint64_t k_{0};
  uint64_t next_{0};
  bool done_{false};
  bool inProcess_{false};
  std::vector<SysModel*> models_{};
  std::vector<int32_t> priorities_{};
};

class SysProcess {
 public:
  SysProcess(Simulation* sim, std::string name, int32_t priority);
  SysProcess(const SysProcess&) = delete;
  SysProcess& operator=(const SysProcess&) = delete;

  //! Adds a task of this simulation, run before lower-priority tasks due at the same time.
  void addTask(SysModelTask& task, int32_t priority = -1);

  const std::string& name() const { return name_; }
  int32_t priority() const { return priority_; }
  const std::vector<SysModelTask*>& tasks() const { return tasks_; }
  const std::vector<int32_t>& taskPriorities() const { return taskPriorities_; }

 private:
  Simulation* sim_{nullptr};
  std::string name_{};
  int32_t priority_{-1};
  std::vector<SysModelTask*> tasks_{};
  std::vector<int32_t> taskPriorities_{};
};

//! One line of the execution order (what runs when several tasks are due at the same time).
struct ExecutionEntry {
  std::string processName{};
  int32_t processPriority{0};
  std::string taskName{};
  int32_t taskPriority{0};
  std::string modelName{};
  int32_t modelPriority{0};
};

class Simulation {
 public:
  Simulation() = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  SysProcess& CreateNewProcess(const std::string& name, int32_t priority = -1);
  //! periodNanos > 0; the first tick is at firstStartNanos.
  SysModelTask& CreateNewTask(const std::string& name, uint64_t periodNanos,
                              uint64_t firstStartNanos = 0);
  void AddModelToTask(const std::string& taskName, SysModel* model, int32_t priority = -1);

  void InitializeSimulation();
  void ConfigureStopTime(uint64_t stopNanos) { stopNanos_ = stopNanos; }
  void ExecuteSimulation();
  //! Called between ticks; true stops the run there (see the file comment).
  using StopPoll = std::function<bool()>;
  static constexpr uint64_t kStopPollTicks = 256;
  void ExecuteSimulation(const StopPoll& poll);
  //! True when the last ExecuteSimulation was stopped by its poll (false after
  //! InitializeSimulation and after a run that reached its stop time).
  bool interrupted() const { return interrupted_; }

  //! [ns] 0 after InitializeSimulation, the stop time after ExecuteSimulation (the last tick's
  //! time when it was interrupted).
  uint64_t currentNanos() const { return currentNanos_; }
  uint64_t stopNanos() const { return stopNanos_; }
  bool isInitialized() const { return initialized_; }
  SysModelTask* findTask(const std::string& name) const;
  SysProcess* findProcess(const std::string& name) const;
  const std::vector<std::unique_ptr<SysProcess>>& processes() const { return processes_; }
  //! Every model in execution order (same-time order; see the file comment).
  std::vector<ExecutionEntry> executionOrder() const;

 private:
  friend class SysModelTask;
  friend class SysProcess;
  void structureChanged(const char* what);
  std::vector<const SysProcess*> sortedProcesses() const;
  void checkModelNotAdded(const SysModel* model) const;

  std::vector<std::unique_ptr<SysProcess>> processes_{};
  std::vector<std::unique_ptr<SysModelTask>> tasks_{};
  std::vector<SysModelTask*> schedule_{};  // tasks in same-time execution order
  uint64_t currentNanos_{0};
  uint64_t stopNanos_{0};
  bool initialized_{false};
  bool running_{false};
  bool interrupted_{false};
};

}  // namespace gimbalkit
