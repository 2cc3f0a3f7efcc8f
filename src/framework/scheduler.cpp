#include "framework/scheduler.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

namespace gimbalkit {
namespace {

constexpr uint64_t kU64Max = std::numeric_limits<uint64_t>::max();

// Rethrows the exception in flight with `context` prepended, keeping the two standard types
// modules throw (invalid_argument for bad input, runtime_error otherwise); anything else (a
// Python error from a Python module, for instance) passes unchanged.
[[noreturn]] void rethrowWithContext(const std::string& context) {
  try {
    throw;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(context + ": " + e.what());
  }
}

void requireName(const char* what, const std::string& name) {
  if (name.empty()) {
    throw std::invalid_argument(std::string(what) + " name is empty: give it a unique name");
  }
}

// Index at which an entry of `priority` goes: after every entry of priority >= it.
std::size_t insertionIndex(const std::vector<int32_t>& priorities, int32_t priority) {
  return static_cast<std::size_t>(
      std::upper_bound(priorities.begin(), priorities.end(), priority, std::greater<>()) -
      priorities.begin());
}

}  // namespace

// ---- SysModelTask ----------------------------------------------------------------------------

SysModelTask::SysModelTask(Simulation* sim, std::string name, uint64_t periodNanos,
                           uint64_t firstStartNanos)
    : sim_(sim), name_(std::move(name)), period_(periodNanos), firstStart_(firstStartNanos) {
  if (period_ == 0) {
    throw std::invalid_argument("task '" + name_ + "': period = 0 ns; the period must be > 0 ns");
  }
  lastK_ = (kU64Max - firstStart_) / period_;
  rewind();
}

void SysModelTask::AddNewObject(SysModel* model, int32_t priority) {
  if (model == nullptr) {
    throw std::invalid_argument("task '" + name_ + "': cannot add a null model");
  }
  if (sim_ != nullptr) sim_->checkModelNotAdded(model);
  const std::size_t at = insertionIndex(priorities_, priority);
  models_.insert(models_.begin() + static_cast<std::ptrdiff_t>(at), model);
  priorities_.insert(priorities_.begin() + static_cast<std::ptrdiff_t>(at), priority);
  if (sim_ != nullptr) sim_->structureChanged("a model was added");
}

void SysModelTask::rewind() {
  k_ = 0;
  next_ = firstStart_;
  done_ = false;
}

void SysModelTask::runTick() {
  const uint64_t t = next_;
  SysModel* const* models = models_.data();
  const std::size_t n = models_.size();
  std::size_t i = 0;
  try {
    for (; i < n; ++i) models[i]->UpdateState(t);
  } catch (...) {
    rethrowWithContext("ExecuteSimulation at t = " + std::to_string(t) + " ns, task '" + name_ +
                       "', model '" + models[i]->displayName() + "'");
  }
  if (k_ == lastK_) {
    done_ = true;
  } else {
    ++k_;
    next_ = firstStart_ + k_ * period_;
  }
}

uint64_t SysModelTask::ticksUntil(uint64_t stopNanos) const {
  if (done_ || next_ > stopNanos) return 0;
  return std::min((stopNanos - next_) / period_, lastK_ - k_) + 1;
}

// ---- SysProcess ------------------------------------------------------------------------------

SysProcess::SysProcess(Simulation* sim, std::string name, int32_t priority)
    : sim_(sim), name_(std::move(name)), priority_(priority) {}

void SysProcess::addTask(SysModelTask& task, int32_t priority) {
  if (task.sim_ != sim_) {
    throw std::invalid_argument("process '" + name_ + "': task '" + task.name() +
                                "' belongs to another simulation");
  }
  if (task.inProcess_) {
    throw std::invalid_argument("process '" + name_ + "': task '" + task.name() +
                                "' is already in a process (a task belongs to one process)");
  }
  const std::size_t at = insertionIndex(taskPriorities_, priority);
  tasks_.insert(tasks_.begin() + static_cast<std::ptrdiff_t>(at), &task);
  taskPriorities_.insert(taskPriorities_.begin() + static_cast<std::ptrdiff_t>(at), priority);
  task.inProcess_ = true;
  sim_->structureChanged("a task was added to a process");
}

// ---- Simulation ------------------------------------------------------------------------------

SysProcess& Simulation::CreateNewProcess(const std::string& name, int32_t priority) {
  requireName("process", name);
  if (findProcess(name) != nullptr) {
    throw std::invalid_argument("CreateNewProcess: a process named '" + name + "' exists already");
  }
  structureChanged("a process was created");
  processes_.push_back(std::make_unique<SysProcess>(this, name, priority));
  return *processes_.back();
}

SysModelTask& Simulation::CreateNewTask(const std::string& name, uint64_t periodNanos,
                                        uint64_t firstStartNanos) {
  requireName("task", name);
  if (findTask(name) != nullptr) {
    throw std::invalid_argument("CreateNewTask: a task named '" + name + "' exists already");
  }
  auto task = std::make_unique<SysModelTask>(this, name, periodNanos, firstStartNanos);
  structureChanged("a task was created");
  tasks_.push_back(std::move(task));
  return *tasks_.back();
}

void Simulation::AddModelToTask(const std::string& taskName, SysModel* model, int32_t priority) {
  SysModelTask* task = findTask(taskName);
  if (task == nullptr) {
    throw std::invalid_argument("AddModelToTask: no task named '" + taskName +
                                "' (create it with CreateNewTask)");
  }
  task->AddNewObject(model, priority);
}

SysModelTask* Simulation::findTask(const std::string& name) const {
  for (const auto& t : tasks_) {
    if (t->name() == name) return t.get();
  }
  return nullptr;
}

SysProcess* Simulation::findProcess(const std::string& name) const {
  for (const auto& p : processes_) {
    if (p->name() == name) return p.get();
  }
  return nullptr;
}

void Simulation::checkModelNotAdded(const SysModel* model) const {
  for (const auto& t : tasks_) {
    if (std::find(t->models_.begin(), t->models_.end(), model) != t->models_.end()) {
      throw std::invalid_argument("model '" + model->displayName() + "' is already in task '" +
                                  t->name() + "' (a model belongs to one task)");
    }
  }
}

void Simulation::structureChanged(const char* what) {
  if (running_) {
    throw std::logic_error(std::string("cannot change the simulation while it runs (") + what +
                           ")");
  }
  initialized_ = false;
}

std::vector<const SysProcess*> Simulation::sortedProcesses() const {
  std::vector<const SysProcess*> procs{};
  for (const auto& p : processes_) procs.push_back(p.get());
  std::stable_sort(procs.begin(), procs.end(), [](const SysProcess* a, const SysProcess* b) {
    return a->priority() > b->priority();
  });
  return procs;
}

std::vector<ExecutionEntry> Simulation::executionOrder() const {
  std::vector<ExecutionEntry> out{};
  for (const SysProcess* p : sortedProcesses()) {
    for (std::size_t i = 0; i < p->tasks().size(); ++i) {
      const SysModelTask* t = p->tasks()[i];
      for (std::size_t j = 0; j < t->models().size(); ++j) {
        out.push_back(ExecutionEntry{p->name(), p->priority(), t->name(), p->taskPriorities()[i],
                                     t->models()[j]->displayName(), t->modelPriorities()[j]});
      }
    }
  }
  return out;
}

void Simulation::InitializeSimulation() {
  if (running_) throw std::logic_error("InitializeSimulation called while the simulation runs");
  for (const auto& t : tasks_) {
    if (!t->inProcess_) {
      throw std::invalid_argument("InitializeSimulation: task '" + t->name() +
                                  "' is in no process: call process.addTask(task)");
    }
  }
  initialized_ = false;
  schedule_.clear();
  for (const SysProcess* p : sortedProcesses()) {
    for (SysModelTask* t : p->tasks()) schedule_.push_back(t);
  }
  currentNanos_ = 0;
  interrupted_ = false;
  for (SysModelTask* t : schedule_) {
    t->rewind();
    for (SysModel* model : t->models_) {
      try {
        model->Reset(0);
      } catch (...) {
        rethrowWithContext("InitializeSimulation: Reset of model '" + model->displayName() +
                           "' in task '" + t->name() + "'");
      }
    }
  }
  initialized_ = true;
}

void Simulation::ExecuteSimulation() { ExecuteSimulation(StopPoll{}); }

void Simulation::ExecuteSimulation(const StopPoll& poll) {
  if (running_) throw std::logic_error("ExecuteSimulation called while the simulation runs");
  if (!initialized_) {
    throw std::logic_error(
        "ExecuteSimulation: the simulation is not initialized (call InitializeSimulation after "
        "creating processes, tasks and models, and after an error)");
  }
  const uint64_t stop = stopNanos_;
  if (stop < currentNanos_) {
    throw std::invalid_argument("ExecuteSimulation: stop time " + std::to_string(stop) +
                                " ns is before the current time " + std::to_string(currentNanos_) +
                                " ns");
  }
  SysModelTask* const* tasks = schedule_.data();
  const std::size_t n = schedule_.size();
  const bool polled = static_cast<bool>(poll);
  uint64_t sincePoll = 0;
  running_ = true;
  interrupted_ = false;
  try {
    for (;;) {
      // Earliest pending tick.
      bool any = false;
      uint64_t t = kU64Max;
      for (std::size_t i = 0; i < n; ++i) {
        const SysModelTask* task = tasks[i];
        if (!task->done_ && task->next_ <= t) {
          t = task->next_;
          any = true;
        }
      }
      if (!any || t > stop) break;
      // Every task due at t, in schedule order.
      for (std::size_t i = 0; i < n; ++i) {
        SysModelTask* task = tasks[i];
        if (!task->done_ && task->next_ == t) task->runTick();
      }
      if (polled && ++sincePoll == kStopPollTicks) {
        sincePoll = 0;
        if (poll()) {
          interrupted_ = true;
          currentNanos_ = t;
          break;
        }
      }
    }
  } catch (...) {
    running_ = false;
    initialized_ = false;
    throw;
  }
  running_ = false;
  if (!interrupted_) currentNanos_ = stop;
}

}  // namespace gimbalkit
