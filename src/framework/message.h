// Messages between modules: an output Message<T> owns a payload and header; an input
// ReadFunctor<T> subscribes to one and reads it (Basilisk's Message / ReadFunctor).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/sys_model.h"

namespace gimbalkit {

struct MsgHeader {
  bool isLinked{false};     //!< some reader subscribed
  bool isWritten{false};    //!< written at least once
  uint64_t timeWritten{0};  //!< [ns] time of the last write
  int64_t moduleID{0};      //!< writer of the last write (0 when written from outside a module)
  uint64_t writeCount{0};   //!< number of writes so far (tells rewrites at the same time apart)
};

template <typename T>
class Message {
 public:
  using Payload = T;

  Message() = default;
  Message(const Message&) = delete;
  Message& operator=(const Message&) = delete;

  void write(const T& payload, int64_t moduleID, uint64_t nanos) {
    payload_ = payload;
    header_.isWritten = true;
    header_.timeWritten = nanos;
    header_.moduleID = moduleID;
    ++header_.writeCount;
  }
  const T& read() const { return payload_; }
  const MsgHeader& header() const { return header_; }
  bool isLinked() const { return header_.isLinked; }
  bool isWritten() const { return header_.isWritten; }
  uint64_t timeWritten() const { return header_.timeWritten; }
  void markLinked() { header_.isLinked = true; }

 private:
  T payload_{};
  MsgHeader header_{};
};

template <typename T>
class ReadFunctor {
 public:
  using Payload = T;

  //! owner and port name appear in the error raised when reading an unconnected input.
  //! owner may be null (a stand-alone reader); it is never dereferenced after it is destroyed.
  ReadFunctor(const SysModel* owner, std::string portName)
      : owner_(owner),
        ownerAlive_(owner ? owner->lifeToken() : std::weak_ptr<const int>{}),
        portName_(std::move(portName)) {}
  ReadFunctor(const ReadFunctor&) = delete;
  ReadFunctor& operator=(const ReadFunctor&) = delete;

  void subscribeTo(Message<T>* msg) {
    if (msg == nullptr) {
      throw std::invalid_argument(where() + ": cannot subscribe to a null message");
    }
    msg->markLinked();
    msg_ = msg;
  }
  void unsubscribe() { msg_ = nullptr; }
  bool isLinked() const { return msg_ != nullptr; }
  bool isWritten() const { return msg_ != nullptr && msg_->isWritten(); }
  uint64_t timeWritten() const { return linked().timeWritten(); }
  const MsgHeader& header() const { return linked().header(); }
  const T& operator()() const { return linked().read(); }
  const std::string& portName() const { return portName_; }
  //! The message this input reads, or nullptr when unconnected.
  Message<T>* linkedMessage() const { return msg_; }
  //! The owning model, or nullptr (stand-alone reader, or owner destroyed).
  const SysModel* owner() const { return ownerAlive_.expired() ? nullptr : owner_; }

  //! For Reset: throw a clear error unless connected.
  void requireLinked() const { (void)linked(); }

 private:
  std::string where() const {
    const SysModel* o = owner();
    std::string who = o ? o->displayName()
                        : (owner_ ? std::string("<destroyed module>") : std::string("<no module>"));
    return who + "." + portName_;
  }
  const Message<T>& linked() const {
    if (msg_ == nullptr) {
      throw std::runtime_error(where() + " is not connected: call " + portName_ +
                               ".subscribeTo(<output message>) before Reset");
    }
    return *msg_;
  }

  const SysModel* owner_{nullptr};
  std::weak_ptr<const int> ownerAlive_{};
  std::string portName_{};
  Message<T>* msg_{nullptr};
};

}  // namespace gimbalkit
