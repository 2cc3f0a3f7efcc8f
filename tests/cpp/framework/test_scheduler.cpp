// Scheduler: execution order across processes, tasks and models; stop-time semantics;
// continued runs; integer tick times over 10^8 ticks; error paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "framework/scheduler.h"

namespace gimbalkit {
namespace {

constexpr uint64_t kU64Max = std::numeric_limits<uint64_t>::max();

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct Call {
  std::string who;
  uint64_t t;
  bool operator==(const Call& o) const { return who == o.who && t == o.t; }
};
std::ostream& operator<<(std::ostream& os, const Call& c) { return os << c.who << "@" << c.t; }

// Appends (ModelTag, t) to a shared log at Reset ("reset") and at each UpdateState.
class Logger : public SysModel {
 public:
  Logger(std::vector<Call>* log, const std::string& tag) : log_(log) { ModelTag = tag; }
  void Reset(uint64_t t) override { log_->push_back(Call{"reset:" + ModelTag, t}); }
  void UpdateState(uint64_t t) override { log_->push_back(Call{ModelTag, t}); }

 private:
  std::vector<Call>* log_{nullptr};
};

// Counts ticks and remembers the last time; the trivial model of the long run.
class Counter : public SysModel {
 public:
  void Reset(uint64_t) override {
    count = 0;
    last = 0;
  }
  void UpdateState(uint64_t t) override {
    ++count;
    last = t;
  }
  uint64_t count{0};
  uint64_t last{0};
};

class Thrower : public SysModel {
 public:
  explicit Thrower(bool inReset) : inReset_(inReset) { ModelTag = "thrower"; }
  void Reset(uint64_t) override {
    if (inReset_) throw std::invalid_argument("bad config value 3");
  }
  void UpdateState(uint64_t t) override {
    if (!inReset_ && t == 20) throw std::runtime_error("boom");
  }

 private:
  bool inReset_{false};
};

std::vector<Call> updatesOnly(const std::vector<Call>& log) {
  std::vector<Call> out{};
  for (const Call& c : log) {
    if (c.who.rfind("reset:", 0) != 0) out.push_back(c);
  }
  return out;
}

TEST(Scheduler, ModelsByPriorityThenInsertionOrder) {
  std::vector<Call> log{};
  Logger a{&log, "a"}, b{&log, "b"}, c{&log, "c"}, d{&log, "d"};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 10));
  sim.AddModelToTask("task", &a, 1);
  sim.AddModelToTask("task", &b, 5);
  sim.AddModelToTask("task", &c, 1);  // tie with a: after a
  sim.AddModelToTask("task", &d);     // default -1: last
  sim.InitializeSimulation();
  sim.ConfigureStopTime(10);
  sim.ExecuteSimulation();
  const std::vector<Call> expected{{"reset:b", 0}, {"reset:a", 0}, {"reset:c", 0}, {"reset:d", 0},
                                   {"b", 0},       {"a", 0},       {"c", 0},       {"d", 0},
                                   {"b", 10},      {"a", 10},      {"c", 10},      {"d", 10}};
  EXPECT_EQ(log, expected);
}

TEST(Scheduler, OrderAcrossProcessesAndTasksWithPeriodsAndOffsets) {
  std::vector<Call> log{};
  Logger fsw{&log, "fsw"}, dyn{&log, "dyn"}, sens{&log, "sens"}, slow{&log, "slow"};
  Simulation sim{};
  SysProcess& low = sim.CreateNewProcess("low", 1);
  SysProcess& high = sim.CreateNewProcess("high", 5);
  SysModelTask& fswTask = sim.CreateNewTask("fswTask", 20, 5);    // 5, 25, 45
  SysModelTask& dynTask = sim.CreateNewTask("dynTask", 10);       // 0, 10, 20, ...
  SysModelTask& sensTask = sim.CreateNewTask("sensTask", 10, 5);  // 5, 15, 25, ...
  SysModelTask& slowTask = sim.CreateNewTask("slowTask", 25);     // 0, 25, 50
  low.addTask(fswTask, 3);
  low.addTask(slowTask, 7);  // runs before fswTask at equal times
  high.addTask(sensTask);
  high.addTask(dynTask, 2);  // runs before sensTask
  sim.AddModelToTask("fswTask", &fsw);
  sim.AddModelToTask("dynTask", &dyn);
  sim.AddModelToTask("sensTask", &sens);
  sim.AddModelToTask("slowTask", &slow);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(50);
  sim.ExecuteSimulation();
  const std::vector<Call> expected{
      {"dyn", 0},  {"slow", 0},  {"sens", 5},  {"fsw", 5},  {"dyn", 10}, {"sens", 15},
      {"dyn", 20}, {"sens", 25}, {"slow", 25}, {"fsw", 25}, {"dyn", 30}, {"sens", 35},
      {"dyn", 40}, {"sens", 45}, {"fsw", 45},  {"dyn", 50}, {"slow", 50}};
  EXPECT_EQ(updatesOnly(log), expected);
  // Reset order = same-time execution order.
  const std::vector<Call> resets(log.begin(), log.begin() + 4);
  EXPECT_EQ(resets, (std::vector<Call>{
                        {"reset:dyn", 0}, {"reset:sens", 0}, {"reset:slow", 0}, {"reset:fsw", 0}}));
  const auto order = sim.executionOrder();
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0].taskName, "dynTask");
  EXPECT_EQ(order[3].modelName, "fsw");
  EXPECT_EQ(order[3].taskPriority, 3);
  EXPECT_EQ(order[3].processPriority, 1);
}

TEST(Scheduler, OrderMatchesBruteForceSort) {
  // Process/task/model layout with ties everywhere; reference: sort every (tick, model) by
  // (time, -procPri, procIndex, -taskPri, taskIndex, -modelPri, modelIndex).
  struct TaskSpec {
    int proc;
    uint64_t period, offset;
    int prio;
  };
  const int procPrio[] = {0, 3, 0};
  const std::vector<TaskSpec> specs{{0, 3, 0, 0}, {1, 4, 1, 0}, {2, 6, 0, 1},
                                    {1, 4, 1, 0}, {0, 5, 2, 2}, {2, 7, 3, -1}};
  std::vector<Call> log{};
  std::vector<std::unique_ptr<Logger>> models{};
  Simulation sim{};
  std::vector<SysProcess*> procs{};
  for (int p = 0; p < 3; ++p) {
    procs.push_back(&sim.CreateNewProcess("p" + std::to_string(p), procPrio[p]));
  }
  using Key = std::tuple<uint64_t, int, int, int, int, int, int>;
  std::vector<std::pair<Key, std::string>> ref{};
  const uint64_t stop = 60;
  std::vector<int> taskIndexInProc(3, 0);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const TaskSpec& s = specs[i];
    const std::string tname = "t" + std::to_string(i);
    procs[s.proc]->addTask(sim.CreateNewTask(tname, s.period, s.offset), s.prio);
    const int taskIdx = taskIndexInProc[s.proc]++;
    for (int j = 0; j < 3; ++j) {
      const int mprio = (j * 7 + static_cast<int>(i)) % 3 - 1;
      const std::string tag = tname + "m" + std::to_string(j);
      models.push_back(std::make_unique<Logger>(&log, tag));
      sim.AddModelToTask(tname, models.back().get(), mprio);
      for (uint64_t t = s.offset; t <= stop; t += s.period) {
        ref.push_back({Key{t, -procPrio[s.proc], s.proc, -s.prio, taskIdx, -mprio, j}, tag});
      }
    }
  }
  std::sort(ref.begin(), ref.end());
  std::vector<Call> expected{};
  for (const auto& r : ref) expected.push_back(Call{r.second, std::get<0>(r.first)});
  sim.InitializeSimulation();
  sim.ConfigureStopTime(stop);
  sim.ExecuteSimulation();
  EXPECT_EQ(updatesOnly(log), expected);
}

TEST(Scheduler, StopTimeBetweenTicksAndContinuedRuns) {
  std::vector<Call> log{};
  Logger m{&log, "m"};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 10, 3));  // 3, 13, 23, ...
  sim.AddModelToTask("task", &m);
  sim.InitializeSimulation();
  EXPECT_EQ(sim.currentNanos(), 0u);
  sim.ConfigureStopTime(25);  // not a tick: runs 3, 13, 23
  sim.ExecuteSimulation();
  EXPECT_EQ(updatesOnly(log), (std::vector<Call>{{"m", 3}, {"m", 13}, {"m", 23}}));
  EXPECT_EQ(sim.currentNanos(), 25u);
  log.clear();
  sim.ExecuteSimulation();  // same stop again: nothing
  EXPECT_TRUE(log.empty());
  sim.ConfigureStopTime(33);  // exactly a tick: runs it
  sim.ExecuteSimulation();
  EXPECT_EQ(log, (std::vector<Call>{{"m", 33}}));
  log.clear();
  sim.ConfigureStopTime(34);  // ticks in (33, 34]: none
  sim.ExecuteSimulation();
  EXPECT_TRUE(log.empty());
  sim.ConfigureStopTime(63);  // (34, 63]: 43, 53, 63
  sim.ExecuteSimulation();
  EXPECT_EQ(log, (std::vector<Call>{{"m", 43}, {"m", 53}, {"m", 63}}));
  EXPECT_EQ(sim.findTask("task")->ticksRun(), 7u);
  EXPECT_EQ(sim.findTask("task")->nextTickNanos(), 73u);
  sim.ConfigureStopTime(50);  // before the current time
  try {
    sim.ExecuteSimulation();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "stop time 50 ns is before the current time 63 ns")) << e.what();
  }
  // Re-initialising rewinds to 0 and resets the models again.
  log.clear();
  sim.InitializeSimulation();
  sim.ConfigureStopTime(3);
  sim.ExecuteSimulation();
  EXPECT_EQ(log, (std::vector<Call>{{"reset:m", 0}, {"m", 3}}));
}

TEST(Scheduler, StopTimeZeroAndOffsetBeyondStop) {
  Counter c0{}, late{};
  Simulation sim{};
  SysProcess& p = sim.CreateNewProcess("proc");
  p.addTask(sim.CreateNewTask("t0", 5));
  p.addTask(sim.CreateNewTask("late", 5, 1000));
  sim.AddModelToTask("t0", &c0);
  sim.AddModelToTask("late", &late);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(0);
  sim.ExecuteSimulation();
  EXPECT_EQ(c0.count, 1u);  // the tick at 0 runs
  EXPECT_EQ(late.count, 0u);
  sim.ConfigureStopTime(999);
  sim.ExecuteSimulation();
  EXPECT_EQ(c0.count, 200u);  // 0, 5, ..., 995
  EXPECT_EQ(late.count, 0u);
}

TEST(Scheduler, TicksNearTheEndOfTimeStop) {
  Counter c{};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 3, kU64Max - 4));
  sim.AddModelToTask("task", &c);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(kU64Max);
  sim.ExecuteSimulation();  // ticks at max-4 and max-1, then none fits: must return
  EXPECT_EQ(c.count, 2u);
  EXPECT_EQ(c.last, kU64Max - 1);
  EXPECT_FALSE(sim.findTask("task")->hasNextTick());
  EXPECT_EQ(sim.findTask("task")->ticksRun(), 2u);

  Counter m{};
  Simulation sim2{};
  sim2.CreateNewProcess("proc").addTask(sim2.CreateNewTask("task", 1, kU64Max));
  sim2.AddModelToTask("task", &m);
  sim2.InitializeSimulation();
  sim2.ConfigureStopTime(kU64Max);
  sim2.ExecuteSimulation();  // a tick exactly at 2^64 - 1
  EXPECT_EQ(m.count, 1u);
  EXPECT_EQ(m.last, kU64Max);
}

TEST(Scheduler, LongRunEndsAtExactlyTheRightTime) {
#if defined(GK_SANITIZE_BUILD) || !defined(NDEBUG)
  const uint64_t kTicks = 2000000;  // Debug / sanitizer build: fewer ticks
#else
  const uint64_t kTicks = 100000000;  // 10^8
#endif
  const uint64_t kPeriod = 100000000;  // 0.1 s
  const uint64_t kOffset = 7;
  Counter c{};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", kPeriod, kOffset));
  sim.AddModelToTask("task", &c);
  sim.InitializeSimulation();
  const uint64_t stop = kOffset + kTicks * kPeriod;
  sim.ConfigureStopTime(stop + kPeriod - 1);  // just before the next tick
  const auto start = std::chrono::steady_clock::now();
  sim.ExecuteSimulation();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(c.count, kTicks + 1);
  EXPECT_EQ(c.last, stop);
  EXPECT_EQ(sim.findTask("task")->nextTickNanos(), stop + kPeriod);
  EXPECT_EQ(sim.currentNanos(), stop + kPeriod - 1);
  std::cout << "[ info ] " << kTicks << " ticks in " << seconds << " s ("
            << seconds / static_cast<double>(kTicks) * 1e9 << " ns/tick)\n";
}

TEST(Scheduler, ErrorPaths) {
  Simulation sim{};
  EXPECT_THROW(sim.CreateNewTask("zero", 0), std::invalid_argument);
  EXPECT_THROW(sim.CreateNewTask("", 10), std::invalid_argument);
  EXPECT_THROW(sim.CreateNewProcess(""), std::invalid_argument);
  SysProcess& p = sim.CreateNewProcess("proc");
  EXPECT_THROW(sim.CreateNewProcess("proc"), std::invalid_argument);
  SysModelTask& t = sim.CreateNewTask("task", 10);
  EXPECT_THROW(sim.CreateNewTask("task", 20), std::invalid_argument);
  Counter c{};
  c.ModelTag = "counter";
  EXPECT_THROW(sim.AddModelToTask("nope", &c), std::invalid_argument);
  EXPECT_THROW(sim.AddModelToTask("task", nullptr), std::invalid_argument);
  sim.AddModelToTask("task", &c);
  try {
    sim.AddModelToTask("task", &c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "'counter' is already in task 'task'")) << e.what();
  }
  SysModelTask& orphan = sim.CreateNewTask("orphan", 10);
  EXPECT_THROW(sim.ExecuteSimulation(), std::logic_error);  // not initialized
  p.addTask(t);
  try {
    sim.InitializeSimulation();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "task 'orphan' is in no process")) << e.what();
  }
  EXPECT_THROW(p.addTask(t), std::invalid_argument);  // already in a process
  SysProcess& p2 = sim.CreateNewProcess("proc2");
  EXPECT_THROW(p2.addTask(t), std::invalid_argument);
  Simulation other{};
  EXPECT_THROW(other.CreateNewProcess("x").addTask(orphan), std::invalid_argument);
  p2.addTask(orphan);
  sim.InitializeSimulation();
  EXPECT_TRUE(sim.isInitialized());
  // A structural change requires a new InitializeSimulation.
  Counter c2{};
  sim.AddModelToTask("orphan", &c2);
  EXPECT_FALSE(sim.isInitialized());
  EXPECT_THROW(sim.ExecuteSimulation(), std::logic_error);
}

TEST(Scheduler, ModelErrorsCarryContextAndRequireReinitialization) {
  Thrower inReset{true};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 10));
  sim.AddModelToTask("task", &inReset);
  try {
    sim.InitializeSimulation();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "Reset of model 'thrower' in task 'task': bad config value 3"))
        << e.what();
  }

  Thrower inUpdate{false};
  Counter after{};
  Simulation sim2{};
  sim2.CreateNewProcess("proc").addTask(sim2.CreateNewTask("task", 10));
  sim2.AddModelToTask("task", &inUpdate, 2);
  sim2.AddModelToTask("task", &after, 1);
  sim2.InitializeSimulation();
  sim2.ConfigureStopTime(100);
  try {
    sim2.ExecuteSimulation();
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "t = 20 ns, task 'task', model 'thrower': boom")) << e.what();
  }
  EXPECT_EQ(after.count, 2u);  // ticks 0 and 10 only
  EXPECT_FALSE(sim2.isInitialized());
  EXPECT_THROW(sim2.ExecuteSimulation(), std::logic_error);
}

}  // namespace
}  // namespace gimbalkit
