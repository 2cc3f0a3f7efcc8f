// Recorder<T>: a SysModel that stores copies of a message (Basilisk's msg.recorder()).
//
// Interval mode (the default): at each tick t of its task the recorder stores a sample when
// t >= nextDue, then sets nextDue to the first point of the grid {t0 + j * interval} after t
// (t0 = the Reset time). interval 0 records every tick. A task slower than the interval records
// every tick; no backlog builds up. The message is recorded even before its first write (then
// the payload is the default one and timeWritten 0).
// On-change mode: a sample is stored at a tick when the message has been written since the
// last stored sample (its header's writeCount changed; a rewrite at the same time counts), or
// when it has been written and nothing is stored yet.
// Reset clears the samples. Storage grows in fixed-size blocks: no reallocation of samples.
// RecorderBase is what any Recorder<T> tells about its memory (for run-size estimates).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "framework/message.h"
#include "framework/sys_model.h"

namespace gimbalkit {

enum class RecordMode { kInterval, kOnChange };

template <typename T>
struct RecordedSample {
  uint64_t time{0};         //!< [ns] tick at which the sample was taken
  uint64_t timeWritten{0};  //!< [ns] the message's timeWritten then
  T payload{};              //!< copy of the message payload
};

//! Append-only sequence in fixed-size blocks: push_back never moves stored elements.
template <typename E>
class ChunkedStore {
 public:
  //! About 64 KiB per block, at least 16 elements.
  static constexpr std::size_t kBlockSize = std::max<std::size_t>(16, 65536 / sizeof(E));

  void push_back(const E& e) {
    if (size_ == blocks_.size() * kBlockSize) {
      blocks_.push_back(std::make_unique<E[]>(kBlockSize));
    }
    blocks_[size_ / kBlockSize][size_ % kBlockSize] = e;
    ++size_;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const E& operator[](std::size_t i) const { return blocks_[i / kBlockSize][i % kBlockSize]; }
  const E& back() const { return (*this)[size_ - 1]; }
  //! Empties the store and frees every block but the first, which is kept for the next samples
  //! (a recorder cleared after every chunk of a streamed run allocates nothing per chunk).
  void clear() {
    if (blocks_.size() > 1) blocks_.resize(1);
    size_ = 0;
  }
  //! Calls f(const E&) for each element in order.
  template <class F>
  void forEach(F&& f) const {
    std::size_t left = size_;
    for (const auto& block : blocks_) {
      const std::size_t n = std::min(left, kBlockSize);
      for (std::size_t k = 0; k < n; ++k) f(block[k]);
      left -= n;
      if (left == 0) break;
    }
  }

 private:
  std::deque<std::unique_ptr<E[]>> blocks_{};
  std::size_t size_{0};
};

class RecorderBase : public SysModel {
 public:
  //! Number of samples stored.
  virtual std::size_t size() const = 0;
  //! [bytes] memory of one stored sample.
  virtual std::size_t sampleBytes() const = 0;
  //! Upper bound on the samples the next `ticks` ticks of its task add when the last of them is
  //! at or before stopNanos.
  virtual uint64_t samplesAtMost(uint64_t ticks, uint64_t stopNanos) const = 0;
};

template <typename T>
class Recorder : public RecorderBase {
 public:
  using Payload = T;
  using Sample = RecordedSample<T>;

  Recorder() = default;
  //! Records msg (subscribes inMsg to it). An interval other than 0 needs kInterval mode.
  explicit Recorder(Message<T>* msg, uint64_t intervalNanos = 0,
                    RecordMode mode = RecordMode::kInterval) {
    if (mode == RecordMode::kOnChange && intervalNanos != 0) {
      throw std::invalid_argument("Recorder: intervalNanos = " + std::to_string(intervalNanos) +
                                  " given in on-change mode, which records every change; "
                                  "use 0 or interval mode");
    }
    mode_ = mode;
    interval_ = intervalNanos;
    inMsg.subscribeTo(msg);
  }

  ReadFunctor<T> inMsg{this, "inMsg"};  //!< the recorded message

  void Reset(uint64_t CurrentSimNanos) override {
    inMsg.requireLinked();
    samples_.clear();
    t0_ = CurrentSimNanos;
    nextDue_ = CurrentSimNanos;
    dueExhausted_ = false;
  }

  void UpdateState(uint64_t CurrentSimNanos) override {
    const Message<T>& msg = *inMsg.linkedMessage();  // Reset checked the link
    if (mode_ == RecordMode::kOnChange) {
      if (!msg.isWritten()) return;
      if (!samples_.empty() && lastWriteCount_ == msg.header().writeCount) return;
    } else {
      if (dueExhausted_ || CurrentSimNanos < nextDue_) return;
    }
    samples_.push_back(Sample{CurrentSimNanos, msg.timeWritten(), msg.read()});
    lastWriteCount_ = msg.header().writeCount;
    if (mode_ == RecordMode::kInterval) advanceDue(CurrentSimNanos);
  }

  //! Basilisk's updateTimeInterval: the new grid (anchored at the Reset time) applies from the
  //! next sample on. Only in interval mode.
  void updateTimeInterval(uint64_t intervalNanos) {
    if (mode_ != RecordMode::kInterval) {
      throw std::invalid_argument(displayName() +
                                  ": updateTimeInterval needs interval mode (this recorder "
                                  "records on change)");
    }
    interval_ = intervalNanos;
    if (!samples_.empty()) {
      advanceDue(samples_.back().time);
    }
  }

  uint64_t intervalNanos() const { return interval_; }
  RecordMode mode() const { return mode_; }
  std::size_t size() const override { return samples_.size(); }
  std::size_t sampleBytes() const override { return sizeof(Sample); }
  uint64_t samplesAtMost(uint64_t ticks, uint64_t stopNanos) const override {
    if (mode_ == RecordMode::kOnChange || interval_ == 0) return ticks;
    if (dueExhausted_ || nextDue_ > stopNanos) return 0;
    return std::min(ticks, (stopNanos - nextDue_) / interval_ + 1);
  }
  const Sample& sample(std::size_t i) const {
    if (i >= samples_.size()) {
      throw std::out_of_range(displayName() + ": sample index " + std::to_string(i) +
                              " out of range [0, " + std::to_string(samples_.size()) + ")");
    }
    return samples_[i];
  }
  const ChunkedStore<Sample>& samples() const { return samples_; }
  //! Drops every sample (recording continues at the next due tick).
  void clear() { samples_.clear(); }

 private:
  // nextDue_ = first grid point t0_ + j * interval_ strictly after t.
  void advanceDue(uint64_t t) {
    const uint64_t maxU = std::numeric_limits<uint64_t>::max();
    if (interval_ == 0) {  // every tick
      if (t == maxU) {
        dueExhausted_ = true;
      } else {
        nextDue_ = t + 1;
      }
      return;
    }
    const uint64_t j = (t - t0_) / interval_ + 1;
    if (j > (maxU - t0_) / interval_) {
      dueExhausted_ = true;  // the next grid point does not fit in uint64_t
      return;
    }
    nextDue_ = t0_ + j * interval_;
  }

  RecordMode mode_{RecordMode::kInterval};
  uint64_t interval_{0};
  uint64_t t0_{0};
  uint64_t nextDue_{0};
  bool dueExhausted_{false};
  uint64_t lastWriteCount_{0};  // writeCount of the message at the last stored sample
  ChunkedStore<Sample> samples_{};
};

}  // namespace gimbalkit
