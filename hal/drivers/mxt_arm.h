// The MELFA arm over MXT real-time external control (REFERENCE.md section 4) on any
// hal::DatagramPort. Heap-free and OS-free, like the ATI driver.
//
// Call Cycle once per arm cycle (7.11 ms on a CR750, 3.5 ms on a CR800):
//   1. it takes the controller's reply to the previous packet, if one came (the newest,
//      matched by the packet counter CCount; older ones are counted late and dropped);
//   2. it sends the next packet: NULL asking for JOINT until the first reply (the
//      handshake), then MOVE with the joint command, every cycle, CCount + 1 each.
// Before the caller's first command, and whenever it gives none, MOVE repeats the last
// command; the first command defaults to the reported position, so the arm does not jump.
// A command more than max_step_rad from the last one on any joint is refused (not sent:
// the last command goes again).
//
// A missing reply is counted; after hold_after_missed in a row the link is lost and Cycle
// says kOffline, which the controller hands to its supervisor as the arm's status (a latched
// hold). The driver keeps sending a packet each cycle, as the controller expects, but NULL:
// nothing moves. When the controller answers again (its program restarted, the arm perhaps
// moved by hand) the handshake is made again: the command starts from the reported position,
// and a caller's command more than max_step_rad from it is refused like any jump. Cycle says
// kOk again from that reply on (the supervisor's hold stays latched until the operator's
// reset).
#pragma once

#include <array>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "hal/datagram_port.h"
#include "hal/drivers/mxt_packet.h"

namespace tactus::hal {

struct MxtArmConfig {
  // An extra feedback block in dat1 (RecvType1): kNone, or e.g. kJointEncoder (8) or
  // kCurrentFeedback (11).
  mxt::DataType extra_feedback = mxt::DataType::kNone;
  std::uint32_t hold_after_missed = 3;  // consecutive missed replies before kOffline
  double max_step_rad = 0.02;           // per cycle and joint (0.02 rad / 3.5 ms = 5.7 rad/s)
  Status Validate() const;
};

struct MxtArmCounters {
  std::uint32_t sent = 0;
  std::uint32_t replies = 0;
  std::uint32_t missed = 0;         // cycles without a reply
  std::uint32_t late = 0;           // replies to an older packet
  std::uint32_t malformed = 0;      // replies that did not decode or were not finite
  std::uint32_t refused_jumps = 0;  // commands beyond max_step_rad
  std::uint32_t send_busy = 0;
  std::uint32_t links_lost = 0;    // hold_after_missed missed in a row, from a ready link
  std::uint32_t rehandshakes = 0;  // the handshake made again after a lost link
};

class MxtArm {
 public:
  MxtArm(DatagramPort& port, const MxtArmConfig& config) : port_(port), config_(config) {}

  // Resets the handshake. kInvalidArgument for a bad configuration.
  Status Start();
  // One arm cycle (see above). `command` (rad, j1..j6) may be null: repeat the last one.
  // kOk: a reply arrived, joints() is fresh; kBusy: no reply this cycle (or still in the
  // first handshake); kOffline: the link lost (hold_after_missed missed in a row) and not
  // answered again yet; kInvalidArgument: the command was refused (a jump, or not finite).
  Status Cycle(const Vec6* command);

  bool ready() const { return handshake_done_; }
  bool lost() const { return lost_; }             // lost and not answered again yet
  const Vec6& joints() const { return joints_; }  // the reported position, rad
  const mxt::Data& extra_feedback() const { return extra_; }
  const Vec6& last_command() const { return command_; }
  std::uint32_t missed_in_row() const { return missed_in_row_; }
  const MxtArmCounters& counters() const { return counters_; }

 private:
  bool TakeReplies();
  void Send();

  DatagramPort& port_;
  MxtArmConfig config_;
  MxtArmCounters counters_;
  bool started_ = false;
  bool handshake_done_ = false;
  bool lost_ = false;
  std::uint32_t c_count_ = 0;  // the counter of the last packet sent
  Vec6 joints_ = Vec6::Zero();
  Vec6 command_ = Vec6::Zero();
  mxt::Data extra_;
  std::uint32_t missed_in_row_ = 0;
  std::array<std::uint8_t, mxt::kPacketBytes> buffer_{};
};

}  // namespace tactus::hal
