// Ring buffer of reusable wrapper packets.
#include "sim/packet_delay_queue.h"

#include <algorithm>

namespace susano::sim {

PacketDelayQueue::PacketDelayQueue(std::size_t initial_capacity)
    : slots_(std::max<std::size_t>(initial_capacity, 1)) {}

SSL_WrapperPacket& PacketDelayQueue::push(double arrival) {
  if (size_ == slots_.size()) grow();
  Slot& slot = slots_[(head_ + size_) % slots_.size()];
  ++size_;
  // Clear() keeps the sub-messages and repeated elements allocated for reuse.
  slot.packet.Clear();
  slot.arrival = arrival;
  return slot.packet;
}

void PacketDelayQueue::pop() {
  if (size_ == 0) return;
  head_ = (head_ + 1) % slots_.size();
  --size_;
}

void PacketDelayQueue::clear() {
  head_ = 0;
  size_ = 0;
}

void PacketDelayQueue::grow() {
  std::vector<Slot> larger(slots_.size() * 2);
  for (std::size_t i = 0; i < size_; ++i) {
    Slot& old = slots_[(head_ + i) % slots_.size()];
    larger[i].packet.Swap(&old.packet);
    larger[i].arrival = old.arrival;
  }
  slots_.swap(larger);
  head_ = 0;
}

}  // namespace susano::sim
