// A list of wrapper packets that keeps its messages between uses, so that a tick that receives
// the same kind of packets as the last one allocates nothing.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "messages_robocup_ssl_wrapper.pb.h"

namespace susano::sim {

class PacketBuffer {
 public:
  /// Forgets the packets; their memory stays for the next ones.
  void clear() { size_ = 0; }
  /// A slot for one more packet, holding whatever an earlier packet left: the caller overwrites it
  /// completely (CopyFrom), which reuses the memory of its repeated fields.
  SSL_WrapperPacket& append() {
    if (size_ == packets_.size()) packets_.emplace_back();
    return packets_[size_++];
  }
  std::span<const SSL_WrapperPacket> packets() const { return {packets_.data(), size_}; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

 private:
  std::vector<SSL_WrapperPacket> packets_;
  std::size_t size_ = 0;
};

}  // namespace susano::sim
