// A first-in first-out queue of SSL-Vision wrapper packets waiting for their arrival time. Its
// slots (and the protobuf memory inside them) are reused, so a steady stream does not allocate.
#pragma once

#include <cstddef>
#include <vector>

#include "messages_robocup_ssl_wrapper.pb.h"

namespace susano::sim {

class PacketDelayQueue {
 public:
  /// Room for `initial_capacity` packets before the first growth (at least one).
  explicit PacketDelayQueue(std::size_t initial_capacity);

  /// A cleared packet at the back, to be filled by the caller, that arrives at `arrival` [s].
  /// The reference is valid until the next push. Grows (doubling) when full.
  SSL_WrapperPacket& push(double arrival);
  /// The oldest packet; the queue must not be empty.
  const SSL_WrapperPacket& front() const { return slots_[head_].packet; }
  /// [s] arrival time of the oldest packet; the queue must not be empty.
  double front_arrival() const { return slots_[head_].arrival; }
  /// Removes the oldest packet (its slot keeps its memory for a later push).
  void pop();
  /// Removes every packet.
  void clear();

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// Packets the queue holds without growing.
  std::size_t capacity() const { return slots_.size(); }

 private:
  struct Slot {
    SSL_WrapperPacket packet;
    double arrival = 0.0;  // [s]
  };
  void grow();

  std::vector<Slot> slots_;
  std::size_t head_ = 0;  // index of the oldest packet
  std::size_t size_ = 0;
};

}  // namespace susano::sim
