// GimbalTable: a handle on one immutable gimbalkit LookupTable, shared (never copied) between the
// extension's modules: GimbalProfiler.getTable() returns a handle on the profiler's table and
// ExactPrescribedMotionStateEffector.setGimbalTable(handle) keeps another reference to the same
// table, as gimbalkit's modules share a shared_ptr<const LookupTable>. Both SWIG modules wrap this
// class from this one header; the SWIG runtime they share (bsk-sdk's) knows it as one type, so a
// handle made by one module is accepted by the other. Copying a handle copies the reference.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "profiles/gimbal_motion_plan.h"
#include "profiles/lookup_table.h"

namespace gkbsk {

class GimbalTable {
 public:
  //! An empty handle (no table): setGimbalTable refuses it.
  GimbalTable() = default;
#ifndef SWIG
  explicit GimbalTable(std::shared_ptr<const gimbalkit::LookupTable> table)
      : table_(std::move(table)), fingerprint_(table_ ? gimbalkit::tableFingerprint(*table_) : 0) {}
  const std::shared_ptr<const gimbalkit::LookupTable>& table() const { return table_; }
#endif
  //! Whether the handle holds a table.
  bool isSet() const { return static_cast<bool>(table_); }
  //! The table's source (its file), "" for an empty handle.
  std::string getSource() const { return table_ ? table_->source() : std::string(); }
  //! The table's fingerprint (gimbalkit::tableFingerprint; 0 for an empty handle), the value the
  //! profiler writes in gimbalMotionProfileOutMsg.tableFingerprint.
  uint64_t getFingerprint() const { return fingerprint_; }
  //! References to this table held by handles and modules (a diagnostic of the sharing).
  long getUseCount() const { return table_.use_count(); }

 private:
  std::shared_ptr<const gimbalkit::LookupTable> table_{};
  uint64_t fingerprint_{0};
};

}  // namespace gkbsk
