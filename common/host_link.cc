#include "common/host_link.h"

namespace tactus::link {

std::uint16_t Crc16(const std::uint8_t* data, std::size_t length) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < length; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<unsigned>(data[i]) << 8U));
    for (int bit = 0; bit < 8; ++bit) {
      const unsigned shifted = static_cast<unsigned>(crc) << 1U;
      crc = static_cast<std::uint16_t>((crc & 0x8000U) != 0 ? shifted ^ 0x1021U : shifted);
    }
  }
  return crc;
}

bool KnownType(std::uint8_t type) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kPilInputs:
    case FrameType::kPilOutputs:
    case FrameType::kPilSummary:
    case FrameType::kTelemetry:
    case FrameType::kCommand:
    case FrameType::kSkill:
    case FrameType::kPlane:
      return true;
  }
  return false;
}

std::size_t EncodeFrame(FrameType type, std::uint8_t sequence, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out) {
  if (length > kMaxPayload) return 0;
  out[0] = kSync;
  out[1] = kHostLinkVersion;
  out[2] = static_cast<std::uint8_t>(type);
  out[3] = sequence;
  out[4] = static_cast<std::uint8_t>(length);
  for (std::size_t i = 0; i < length; ++i) out[kHeaderBytes + i] = payload[i];
  const std::uint16_t crc = Crc16(out + 1, kHeaderBytes - 1 + length);
  out[kHeaderBytes + length] = static_cast<std::uint8_t>(crc >> 8);
  out[kHeaderBytes + length + 1] = static_cast<std::uint8_t>(crc);
  return kHeaderBytes + length + 2;
}

Status FrameDecoder::Push(std::uint8_t byte) {
  switch (stage_) {
    case Stage::kHunt:
      if (byte == kSync) {
        stage_ = Stage::kVersion;
      } else {
        ++skipped_;
      }
      return Status::kBusy;
    case Stage::kVersion:
      checked_[0] = byte;
      if (byte != kHostLinkVersion) break;
      stage_ = Stage::kType;
      return Status::kBusy;
    case Stage::kType:
      checked_[1] = byte;
      if (!KnownType(byte)) break;
      frame_.type = static_cast<FrameType>(byte);
      stage_ = Stage::kSequence;
      return Status::kBusy;
    case Stage::kSequence:
      checked_[2] = byte;
      frame_.sequence = byte;
      stage_ = Stage::kLength;
      return Status::kBusy;
    case Stage::kLength:
      checked_[3] = byte;
      if (byte > kMaxPayload) break;
      frame_.length = byte;
      received_ = 0;
      stage_ = byte == 0 ? Stage::kCrcHigh : Stage::kPayload;
      return Status::kBusy;
    case Stage::kPayload:
      frame_.payload[received_] = byte;
      checked_[kHeaderBytes - 1 + received_] = byte;
      if (++received_ == frame_.length) stage_ = Stage::kCrcHigh;
      return Status::kBusy;
    case Stage::kCrcHigh:
      crc_ = static_cast<std::uint16_t>(std::uint16_t{byte} << 8);
      stage_ = Stage::kCrcLow;
      return Status::kBusy;
    case Stage::kCrcLow:
      crc_ = static_cast<std::uint16_t>(crc_ | byte);
      stage_ = Stage::kHunt;
      if (crc_ != Crc16(checked_.data(), kHeaderBytes - 1 + frame_.length)) {
        ++dropped_;
        return Status::kCorrupt;
      }
      return Status::kOk;
  }
  // A bad version, type or length: drop what was read and look for the next sync.
  stage_ = byte == kSync ? Stage::kVersion : Stage::kHunt;
  ++dropped_;
  return Status::kCorrupt;
}

}  // namespace tactus::link
