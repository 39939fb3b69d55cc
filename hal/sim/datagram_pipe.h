// Two connected in-memory DatagramPorts (a and b): what one end sends, the other receives,
// in order, up to 8 datagrams of up to 256 bytes waiting. Tests and the simulated rig use it
// where real deployments use UDP. Heap-free; `lose` drops what is sent.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/datagram_port.h"

namespace tactus::sim {

class DatagramPipe {
 public:
  class End final : public hal::DatagramPort {
   public:
    bool lose = false;  // drop everything this end sends

   private:
    friend class DatagramPipe;
    struct Slot {
      std::array<std::uint8_t, 256> bytes{};
      std::size_t length = 0;
    };
    Status DoSend(const std::uint8_t* data, std::size_t length) override {
      if (length > 256) return Status::kInvalidArgument;
      if (lose) return Status::kOk;
      if (peer_->size_ == peer_->queue_.size()) {
        ++counters_.send_busy;
        return Status::kBusy;
      }
      Slot& s = peer_->queue_[(peer_->head_ + peer_->size_) % peer_->queue_.size()];
      for (std::size_t i = 0; i < length; ++i) s.bytes[i] = data[i];
      s.length = length;
      ++peer_->size_;
      ++counters_.sent;
      return Status::kOk;
    }
    Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override {
      while (size_ > 0) {
        const Slot& s = queue_[head_];
        head_ = (head_ + 1) % queue_.size();
        --size_;
        if (s.length > capacity) {
          ++counters_.truncated;
          continue;
        }
        for (std::size_t i = 0; i < s.length; ++i) data[i] = s.bytes[i];
        length = s.length;
        ++counters_.received;
        return Status::kOk;
      }
      return Status::kBusy;
    }
    const hal::DatagramCounters& DoCounters() const override { return counters_; }

    End* peer_ = nullptr;
    std::array<Slot, 8> queue_{};
    std::size_t head_ = 0, size_ = 0;
    hal::DatagramCounters counters_;
  };

  DatagramPipe() {
    a.peer_ = &b;
    b.peer_ = &a;
  }
  DatagramPipe(const DatagramPipe&) = delete;
  DatagramPipe& operator=(const DatagramPipe&) = delete;

  End a, b;
};

}  // namespace tactus::sim
