// A haptic master (Phantom Omni / Geomagic Touch) as the host sees it: the stylus pose and
// buttons at the servo rate (1 kHz nominal), and a force-feedback command. Behind this small
// interface any driver (the UDP bridge, OpenHaptics, a replayed or scripted stylus) can feed
// tactus (REFERENCE.md section 5).
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::hal {

struct StylusSample {
  std::uint64_t timestamp_ns = 0;
  Vec3 position = Vec3::Zero();  // m, the device's frame
  Quat orientation = Quat::Identity();
  bool grey = false;   // button 1 (the clutch in tactus teleop)
  bool white = false;  // button 2
};

class HapticDevice {
 public:
  // kOk with a sample, kBusy when none is due yet, kNotEnoughData once a replay has ended.
  [[nodiscard]] Status Read(std::uint64_t now_ns, StylusSample& out) { return DoRead(now_ns, out); }
  // The force to render, N, device frame. The device clips it to its maximum.
  void SetForce(std::uint64_t now_ns, const Vec3& force) { DoSetForce(now_ns, force); }

 private:
  virtual Status DoRead(std::uint64_t now_ns, StylusSample& out) = 0;
  virtual void DoSetForce(std::uint64_t now_ns, const Vec3& force) = 0;

 protected:
  // Not deleted through the interface (nothing is heap-allocated): no virtual destructor,
  // so no deleting destructor pulling operator delete into a firmware image.
  ~HapticDevice() = default;
};

}  // namespace tactus::hal
