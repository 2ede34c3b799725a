// Several observers attached as one: the machine takes a single Observer*, and a run may want
// statistics, a timeline and an instruction trace at once. Events reach each in list order.
#pragma once

#include <vector>

#include "simt/observer.h"

namespace vksim::trace {

class ObserverList : public simt::Observer {
 public:
  void Add(simt::Observer* observer) {
    if (observer != nullptr) observers_.push_back(observer);
  }
  bool empty() const { return observers_.empty(); }

  void OnLaunchBegin(const simt::LaunchInfo& launch) override {
    for (simt::Observer* o : observers_) o->OnLaunchBegin(launch);
  }
  void OnLaunchEnd(const simt::LaunchInfo& launch) override {
    for (simt::Observer* o : observers_) o->OnLaunchEnd(launch);
  }
  void OnWorkgroupBegin(const simt::Dim3& workgroup) override {
    for (simt::Observer* o : observers_) o->OnWorkgroupBegin(workgroup);
  }
  void OnWorkgroupEnd(const simt::Dim3& workgroup) override {
    for (simt::Observer* o : observers_) o->OnWorkgroupEnd(workgroup);
  }
  void OnWarpResume(const simt::WarpId& warp) override {
    for (simt::Observer* o : observers_) o->OnWarpResume(warp);
  }
  void OnWarpPause(const simt::WarpId& warp, simt::WarpPause why) override {
    for (simt::Observer* o : observers_) o->OnWarpPause(warp, why);
  }
  void OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override {
    for (simt::Observer* o : observers_) o->OnInstruction(warp, instruction, active);
  }
  // Batches only when every observer takes them; else each gets OnInstruction in order.
  bool WantsInstructionBatches() const override {
    for (const simt::Observer* o : observers_) {
      if (!o->WantsInstructionBatches()) return false;
    }
    return !observers_.empty();
  }
  void OnInstructions(const simt::WarpId& warp, std::span<const simt::InstructionEvent> batch) override {
    for (simt::Observer* o : observers_) o->OnInstructions(warp, batch);
  }
  bool WantsRegisters() const override {
    for (const simt::Observer* o : observers_) {
      if (o->WantsRegisters()) return true;
    }
    return false;
  }
  void OnRegisters(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active,
                   const std::byte* registers) override {
    for (simt::Observer* o : observers_) {
      if (o->WantsRegisters()) o->OnRegisters(warp, instruction, active, registers);
    }
  }
  void OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction, const simt::MemoryAccess& access) override {
    for (simt::Observer* o : observers_) o->OnMemoryAccess(warp, instruction, access);
  }
  bool WantsMemoryValues() const override {
    for (const simt::Observer* o : observers_) {
      if (o->WantsMemoryValues()) return true;
    }
    return false;
  }
  void OnBarrier(const simt::WarpId& warp, uint32_t instruction) override {
    for (simt::Observer* o : observers_) o->OnBarrier(warp, instruction);
  }
  void OnDivergence(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active,
                    std::span<const simt::LaneMask> paths) override {
    for (simt::Observer* o : observers_) o->OnDivergence(warp, instruction, active, paths);
  }
  void OnReconvergence(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override {
    for (simt::Observer* o : observers_) o->OnReconvergence(warp, instruction, active);
  }

 private:
  std::vector<simt::Observer*> observers_;
};

}  // namespace vksim::trace
