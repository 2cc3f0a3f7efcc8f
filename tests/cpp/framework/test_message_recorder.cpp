// Message / ReadFunctor behaviour and Recorder<T> modes and storage.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/message.h"
#include "framework/messages.h"
#include "framework/recorder.h"
#include "framework/scheduler.h"

namespace gimbalkit {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Writes theta = t / 1e9 to its output every `every`-th tick (counting from its first tick).
class Writer : public SysModel {
 public:
  explicit Writer(int every = 1) : every_(every) {}
  void Reset(uint64_t) override { count_ = 0; }
  void UpdateState(uint64_t t) override {
    if (count_++ % every_ == 0) {
      StepperMotorMsgPayload p{};
      p.theta = static_cast<double>(t) * 1e-9;
      p.stepCount = count_;
      outMsg.write(p, moduleID, t);
    }
  }
  Message<StepperMotorMsgPayload> outMsg{};

 private:
  int every_{1};
  int count_{0};
};

// A module whose Reset requires its input to be connected.
class NeedsInput : public SysModel {
 public:
  void Reset(uint64_t) override { cmdInMsg.requireLinked(); }
  void UpdateState(uint64_t) override { last_ = cmdInMsg().stepsCommanded; }
  ReadFunctor<MotorStepCommandMsgPayload> cmdInMsg{this, "cmdInMsg"};
  int last_{0};
};

TEST(Message, WriteReadHeader) {
  Message<MotorStepCommandMsgPayload> msg{};
  EXPECT_FALSE(msg.isWritten());
  EXPECT_FALSE(msg.isLinked());
  msg.write(MotorStepCommandMsgPayload{7}, 42, 1234);
  EXPECT_TRUE(msg.isWritten());
  EXPECT_EQ(msg.read().stepsCommanded, 7);
  EXPECT_EQ(msg.header().timeWritten, 1234u);
  EXPECT_EQ(msg.header().moduleID, 42);

  ReadFunctor<MotorStepCommandMsgPayload> reader{nullptr, "reader"};
  EXPECT_FALSE(reader.isLinked());
  EXPECT_FALSE(reader.isWritten());
  reader.subscribeTo(&msg);
  EXPECT_TRUE(msg.isLinked());
  EXPECT_TRUE(reader.isWritten());
  EXPECT_EQ(reader().stepsCommanded, 7);
  EXPECT_EQ(reader.timeWritten(), 1234u);
  EXPECT_EQ(reader.linkedMessage(), &msg);
  reader.unsubscribe();
  EXPECT_FALSE(reader.isLinked());
}

TEST(Message, UnconnectedReadNamesModuleAndPort) {
  NeedsInput mod{};
  mod.ModelTag = "controller";
  for (int which = 0; which < 4; ++which) {
    try {
      if (which == 0) (void)mod.cmdInMsg();
      if (which == 1) mod.cmdInMsg.requireLinked();
      if (which == 2) (void)mod.cmdInMsg.timeWritten();
      if (which == 3) (void)mod.cmdInMsg.header();
      FAIL() << "no throw for case " << which;
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(contains(e.what(), "controller.cmdInMsg is not connected")) << e.what();
    }
  }
  EXPECT_THROW(mod.cmdInMsg.subscribeTo(nullptr), std::invalid_argument);
}

TEST(Message, ReaderOutlivingItsOwnerDoesNotTouchIt) {
  auto owner = std::make_unique<NeedsInput>();
  owner->ModelTag = "gone";
  ReadFunctor<MotorStepCommandMsgPayload> reader{owner.get(), "port"};
  EXPECT_EQ(reader.owner(), owner.get());
  owner.reset();
  EXPECT_EQ(reader.owner(), nullptr);
  try {
    (void)reader();
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "<destroyed module>.port")) << e.what();
  }
}

TEST(Message, ResetFailsClearlyWhenRequiredInputMissing) {
  NeedsInput mod{};
  mod.ModelTag = "ctl";
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 10));
  sim.AddModelToTask("task", &mod);
  try {
    sim.InitializeSimulation();
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "Reset of model 'ctl'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "ctl.cmdInMsg is not connected")) << e.what();
  }
  EXPECT_FALSE(sim.isInitialized());
  Message<MotorStepCommandMsgPayload> cmd{};
  cmd.write(MotorStepCommandMsgPayload{3}, 0, 0);
  mod.cmdInMsg.subscribeTo(&cmd);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(0);
  sim.ExecuteSimulation();
  EXPECT_EQ(mod.last_, 3);
}

TEST(ChunkedStore, GrowsWithoutMovingElementsAndClears) {
  ChunkedStore<RecordedSample<StepperMotorMsgPayload>> store{};
  using Store = decltype(store);
  const std::size_t n = 5 * Store::kBlockSize + 3;
  RecordedSample<StepperMotorMsgPayload> s{};
  s.time = 0;
  store.push_back(s);
  const auto* first = &store[0];
  for (std::size_t i = 1; i < n; ++i) {
    s.time = i;
    s.payload.stepCount = static_cast<int>(i);
    store.push_back(s);
  }
  EXPECT_EQ(&store[0], first);  // no reallocation of stored samples
  ASSERT_EQ(store.size(), n);
  std::size_t i = 0;
  bool ordered = true;
  store.forEach([&](const RecordedSample<StepperMotorMsgPayload>& e) {
    ordered = ordered && e.time == i && e.payload.stepCount == static_cast<int>(i);
    ++i;
  });
  EXPECT_TRUE(ordered);
  EXPECT_EQ(i, n);
  EXPECT_EQ(store.back().time, n - 1);
  store.clear();
  EXPECT_TRUE(store.empty());
  store.push_back(s);
  EXPECT_EQ(store.size(), 1u);
  EXPECT_EQ(&store[0], first);  // the first block is kept for reuse
  std::size_t visited = 0;
  store.forEach([&](const RecordedSample<StepperMotorMsgPayload>&) { ++visited; });
  EXPECT_EQ(visited, 1u);
}

// Runs a writer (every tick) and `rec` in one task of `period` until `stop`.
std::vector<uint64_t> recordedTimes(Recorder<StepperMotorMsgPayload>& rec, Writer& writer,
                                    uint64_t period, uint64_t stop, uint64_t offset = 0) {
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", period, offset));
  sim.AddModelToTask("task", &writer, 10);
  sim.AddModelToTask("task", &rec, 0);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(stop);
  sim.ExecuteSimulation();
  std::vector<uint64_t> out{};
  rec.samples().forEach(
      [&](const RecordedSample<StepperMotorMsgPayload>& s) { out.push_back(s.time); });
  return out;
}

TEST(Recorder, IntervalZeroRecordsEveryTick) {
  Writer w{};
  Recorder<StepperMotorMsgPayload> rec{&w.outMsg};
  EXPECT_EQ(recordedTimes(rec, w, 3, 12), (std::vector<uint64_t>{0, 3, 6, 9, 12}));
  EXPECT_DOUBLE_EQ(rec.sample(2).payload.theta, 6e-9);
  EXPECT_EQ(rec.sample(2).timeWritten, 6u);
  EXPECT_THROW(rec.sample(5), std::out_of_range);
}

TEST(Recorder, IntervalRecordsFirstTickAtOrAfterEachGridPoint) {
  Writer w{};
  Recorder<StepperMotorMsgPayload> rec{&w.outMsg, 5};
  // Grid 0, 5, 10, 15, 20, 25, 30; ticks every 3 ns.
  EXPECT_EQ(recordedTimes(rec, w, 3, 31), (std::vector<uint64_t>{0, 6, 12, 15, 21, 27, 30}));
  // Interval shorter than the period: every tick, no backlog.
  Recorder<StepperMotorMsgPayload> fast{&w.outMsg, 2};
  EXPECT_EQ(recordedTimes(fast, w, 7, 28), (std::vector<uint64_t>{0, 7, 14, 21, 28}));
  // Equal to a multiple of the period.
  Recorder<StepperMotorMsgPayload> every3{&w.outMsg, 30};
  EXPECT_EQ(recordedTimes(every3, w, 10, 100), (std::vector<uint64_t>{0, 30, 60, 90}));
}

TEST(Recorder, IntervalMatchesBruteForceGridRule) {
  for (uint64_t period : {1u, 3u, 7u, 10u}) {
    for (uint64_t interval : {1u, 4u, 10u, 25u}) {
      Writer w{};
      Recorder<StepperMotorMsgPayload> rec{&w.outMsg, interval};
      const uint64_t offset = 2, stop = 200;
      std::vector<uint64_t> expected{};
      uint64_t last = 0;
      bool have = false;
      for (uint64_t t = offset; t <= stop; t += period) {
        // Record when some grid point g (multiple of interval) satisfies last < g <= t.
        const bool due = !have || (t / interval > last / interval);
        if (due) {
          expected.push_back(t);
          last = t;
          have = true;
        }
      }
      EXPECT_EQ(recordedTimes(rec, w, period, stop, offset), expected)
          << "period " << period << " interval " << interval;
    }
  }
}

TEST(Recorder, OnChangeRecordsOnlyNewWrites) {
  Writer w{4};  // writes at its ticks 0, 4, 8, ...
  Recorder<StepperMotorMsgPayload> rec{&w.outMsg, 0, RecordMode::kOnChange};
  // Writer runs every 10 ns starting at 10, so it writes at 10, 50, 90.
  EXPECT_EQ(recordedTimes(rec, w, 10, 100, 10), (std::vector<uint64_t>{10, 50, 90}));
  EXPECT_EQ(rec.sample(1).timeWritten, 50u);
  EXPECT_DOUBLE_EQ(rec.sample(1).payload.theta, 50e-9);
}

TEST(Recorder, OnChangeRecordsARewriteAtTheSameTime) {
  Message<MotorStepCommandMsgPayload> msg{};
  Recorder<MotorStepCommandMsgPayload> rec{&msg, 0, RecordMode::kOnChange};
  rec.Reset(0);
  msg.write(MotorStepCommandMsgPayload{1}, 0, 0);
  rec.UpdateState(0);
  rec.UpdateState(1);                              // no new write: nothing stored
  msg.write(MotorStepCommandMsgPayload{2}, 0, 0);  // new content, same timeWritten
  rec.UpdateState(2);
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(rec.sample(1).payload.stepsCommanded, 2);
  EXPECT_EQ(rec.sample(1).timeWritten, 0u);
}

TEST(Recorder, OnChangeWaitsForFirstWriteAndSeesWritesFromOtherTasks) {
  Message<MotorStepCommandMsgPayload> msg{};
  Recorder<MotorStepCommandMsgPayload> rec{&msg, 0, RecordMode::kOnChange};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("rec", 1));
  sim.AddModelToTask("rec", &rec);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(10);
  sim.ExecuteSimulation();
  EXPECT_EQ(rec.size(), 0u);  // never written
  msg.write(MotorStepCommandMsgPayload{5}, 0, 10);
  sim.ConfigureStopTime(20);
  sim.ExecuteSimulation();
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_EQ(rec.sample(0).time, 11u);
  EXPECT_EQ(rec.sample(0).payload.stepsCommanded, 5);
}

TEST(Recorder, ClearResetAndUpdateTimeInterval) {
  Writer w{};
  Recorder<StepperMotorMsgPayload> rec{&w.outMsg, 10};
  Simulation sim{};
  sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 1));
  sim.AddModelToTask("task", &w, 1);
  sim.AddModelToTask("task", &rec, 0);
  sim.InitializeSimulation();
  sim.ConfigureStopTime(25);
  sim.ExecuteSimulation();
  EXPECT_EQ(rec.size(), 3u);  // 0, 10, 20
  rec.clear();
  EXPECT_EQ(rec.size(), 0u);
  sim.ConfigureStopTime(35);
  sim.ExecuteSimulation();
  ASSERT_EQ(rec.size(), 1u);  // 30
  EXPECT_EQ(rec.sample(0).time, 30u);
  rec.updateTimeInterval(4);  // grid 0, 4, 8, ...: due at 32; ticks up to 35 have run
  sim.ConfigureStopTime(41);
  sim.ExecuteSimulation();  // ticks 36..41: records 36 (first at or after 32) and 40
  ASSERT_EQ(rec.size(), 3u);
  EXPECT_EQ(rec.sample(1).time, 36u);
  EXPECT_EQ(rec.sample(2).time, 40u);
  sim.InitializeSimulation();  // Reset clears
  EXPECT_EQ(rec.size(), 0u);
}

TEST(Recorder, ErrorPaths) {
  Message<MotorStepCommandMsgPayload> msg{};
  EXPECT_THROW((Recorder<MotorStepCommandMsgPayload>{&msg, 5, RecordMode::kOnChange}),
               std::invalid_argument);
  EXPECT_THROW((Recorder<MotorStepCommandMsgPayload>{nullptr}), std::invalid_argument);
  Recorder<MotorStepCommandMsgPayload> onChange{&msg, 0, RecordMode::kOnChange};
  EXPECT_THROW(onChange.updateTimeInterval(3), std::invalid_argument);
  Recorder<MotorStepCommandMsgPayload> unlinked{};
  unlinked.ModelTag = "rec";
  try {
    unlinked.Reset(0);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "rec.inMsg is not connected")) << e.what();
  }
}

}  // namespace
}  // namespace gimbalkit
