// libFuzzer: the host link's frame decoder, the PIL and tactus-fw payload decoders behind it
// (common/pil_messages.h, common/fw_messages.h), and CAN frames in datagrams
// (common/can_datagram.h).
// Properties: no crash or undefined behaviour on any byte stream; every frame the decoder
// accepts has a legal length and re-encodes to bytes that decode to the same frame; every
// payload a message decoder accepts re-encodes to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "common/can_datagram.h"
#include "common/fw_messages.h"
#include "common/host_link.h"
#include "common/pil_messages.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

using tactus::Status;
namespace link = tactus::link;

[[noreturn]] void Fail(const char* what) { tactus::fuzz::Fail("fuzz_host_link", what); }

template <typename Message>
void RoundTrip(const std::uint8_t* payload, std::size_t length) {
  Message m;
  if (link::Decode(payload, length, m) != Status::kOk) return;
  std::uint8_t again[link::kMaxPayload];
  const std::size_t n = link::Encode(m, again);
  if (n != length) Fail("a decoded message re-encodes to another length");
  Message back;
  if (link::Decode(again, n, back) != Status::kOk) Fail("a re-encoded message does not decode");
  std::uint8_t third[link::kMaxPayload];
  if (link::Encode(back, third) != n || std::memcmp(again, third, n) != 0)
    Fail("encode(decode(encode(m))) differs from encode(m)");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  link::FrameDecoder decoder;
  for (std::size_t i = 0; i < size; ++i) {
    if (decoder.Push(data[i]) != Status::kOk) continue;
    const link::Frame& f = decoder.frame();
    if (f.length > link::kMaxPayload) Fail("a frame longer than kMaxPayload");
    std::uint8_t bytes[link::kMaxFrameBytes];
    const std::size_t n = link::EncodeFrame(f.type, f.sequence, f.payload.data(), f.length, bytes);
    if (n == 0) Fail("an accepted frame does not re-encode");
    link::FrameDecoder second;
    Status last = Status::kBusy;
    for (std::size_t k = 0; k < n; ++k) last = second.Push(bytes[k]);
    if (last != Status::kOk || second.frame().length != f.length ||
        std::memcmp(second.frame().payload.data(), f.payload.data(), f.length) != 0)
      Fail("a re-encoded frame does not decode to itself");
    RoundTrip<link::PilInputs>(f.payload.data(), f.length);
    RoundTrip<link::PilOutputs>(f.payload.data(), f.length);
    RoundTrip<link::PilSummary>(f.payload.data(), f.length);
    RoundTrip<link::Telemetry>(f.payload.data(), f.length);
    RoundTrip<link::LinkCommand>(f.payload.data(), f.length);
    RoundTrip<link::SkillMessage>(f.payload.data(), f.length);
    RoundTrip<link::PlaneMessage>(f.payload.data(), f.length);
  }
  // The payload decoders straight on the input too (most inputs are not frames).
  if (size <= link::kMaxPayload) {
    RoundTrip<link::PilInputs>(data, size);
    RoundTrip<link::PilOutputs>(data, size);
    RoundTrip<link::PilSummary>(data, size);
    RoundTrip<link::Telemetry>(data, size);
    RoundTrip<link::LinkCommand>(data, size);
    RoundTrip<link::SkillMessage>(data, size);
    RoundTrip<link::PlaneMessage>(data, size);
  }
  // A CAN datagram: what decodes re-encodes to a datagram that decodes to the same frame.
  tactus::CanFrame frame;
  if (tactus::DecodeCanDatagram(data, size, frame) == Status::kOk) {
    if (frame.len > 8) Fail("a CAN datagram decoded to more than 8 bytes");
    std::uint8_t bytes[tactus::kCanDatagramBytes];
    if (!tactus::EncodeCanDatagram(frame, bytes)) Fail("a decoded CAN frame does not encode");
    tactus::CanFrame back;
    if (tactus::DecodeCanDatagram(bytes, sizeof bytes, back) != Status::kOk ||
        back.id != frame.id || back.len != frame.len || back.data != frame.data)
      Fail("a CAN datagram does not round-trip");
  }
  return 0;
}
