// Writes the host-link seed corpus (tests/fuzz/corpus/host_link/): one valid frame of each
// PIL and tactus-fw message, two frames back to back, a frame with a bad checksum and a CAN
// datagram, from the real
// encoders (so the fuzzer starts from inputs that reach deep into the decoders).
//   write_host_link_seeds DIR
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "common/can_datagram.h"
#include "common/fw_messages.h"
#include "common/host_link.h"
#include "common/pil_messages.h"

namespace link = tactus::link;

namespace {

std::vector<std::uint8_t> Frame(link::FrameType type, std::uint8_t sequence,
                                const std::uint8_t* payload, std::size_t length) {
  std::vector<std::uint8_t> out(link::kMaxFrameBytes);
  out.resize(link::EncodeFrame(type, sequence, payload, length, out.data()));
  return out;
}

bool Write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_host_link_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::uint8_t payload[link::kMaxPayload];
  link::PilInputs in;
  in.now_ns = 123456789;
  in.ft_new = in.arm_cycle = in.link_alive = true;
  in.command = 1;
  in.ft_raw = {0.5F, -0.25F, 2.0F, 0.001F, -0.002F, 0.0F};
  in.joints = {0.1F, 0.2F, 0.3F, 0.4F, 0.5F, 0.6F};
  const auto inputs = Frame(link::FrameType::kPilInputs, 7, payload, link::Encode(in, payload));
  link::PilOutputs outp;
  outp.arm_command_valid = outp.contact_recorded = outp.in_contact = true;
  outp.state = 3;
  outp.contact.point = {0.01F, 0.02F, 0.03F};
  outp.contact.normal = {0.0F, 0.0F, 1.0F};
  outp.contact.normal_force = 1.5F;
  const auto outputs = Frame(link::FrameType::kPilOutputs, 8, payload, link::Encode(outp, payload));
  link::PilSummary sum;
  sum.planes_closed = 9;
  sum.done = true;
  sum.stiffness = 2000.0F;
  const auto summary = Frame(link::FrameType::kPilSummary, 9, payload, link::Encode(sum, payload));
  link::Telemetry tel;
  tel.now_ns = 987654321;
  tel.health = link::kHealthSensor | link::kHealthArm;
  tel.outputs = outp;
  tel.outputs.pose = true;
  const auto telemetry =
      Frame(link::FrameType::kTelemetry, 10, payload, link::Encode(tel, payload));
  link::LinkCommand cmd;
  cmd.command = 1;
  cmd.set_force_limit = true;
  cmd.force_limit_n = 5.0F;
  const auto command = Frame(link::FrameType::kCommand, 11, payload, link::Encode(cmd, payload));
  tactus::CanFrame can;
  can.id = 0x200;
  can.len = 8;
  can.data = {1, 2, 3, 4, 5, 6, 7, 8};
  std::vector<std::uint8_t> can_bytes(tactus::kCanDatagramBytes);
  tactus::EncodeCanDatagram(can, can_bytes.data());
  std::vector<std::uint8_t> both = inputs;
  both.insert(both.end(), outputs.begin(), outputs.end());
  std::vector<std::uint8_t> bad = summary;
  bad.back() ^= 0x01;
  const bool ok =
      Write(dir + "/pil_inputs.bin", inputs) && Write(dir + "/pil_outputs.bin", outputs) &&
      Write(dir + "/pil_summary.bin", summary) && Write(dir + "/two_frames.bin", both) &&
      Write(dir + "/bad_crc.bin", bad) && Write(dir + "/telemetry.bin", telemetry) &&
      Write(dir + "/command.bin", command) && Write(dir + "/can_datagram.bin", can_bytes);
  if (!ok) {
    std::fprintf(stderr, "write_host_link_seeds: cannot write into %s\n", dir.c_str());
    return 1;
  }
  return 0;
}
