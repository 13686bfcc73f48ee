// The delay queue: first in, first out; growth keeps the order; steady use does not grow it.
#include <gtest/gtest.h>

#include "sim/packet_delay_queue.h"

namespace susano::sim {
namespace {

TEST(PacketDelayQueue, FirstInFirstOutAcrossGrowth) {
  PacketDelayQueue queue(2);
  for (std::uint32_t i = 0; i < 10; ++i) {
    queue.push(0.1 * i).mutable_detection()->set_frame_number(i);
    if (i == 3) {  // wrap the ring before it grows
      EXPECT_EQ(queue.front().detection().frame_number(), 0u);
      queue.pop();
    }
  }
  EXPECT_EQ(queue.size(), 9u);
  for (std::uint32_t i = 1; i < 10; ++i) {
    ASSERT_FALSE(queue.empty());
    EXPECT_EQ(queue.front().detection().frame_number(), i);
    EXPECT_DOUBLE_EQ(queue.front_arrival(), 0.1 * i);
    queue.pop();
  }
  EXPECT_TRUE(queue.empty());
}

TEST(PacketDelayQueue, PushedPacketsAreCleared) {
  PacketDelayQueue queue(1);
  queue.push(0.0).mutable_detection()->add_balls()->set_x(1.0f);
  queue.pop();
  const SSL_WrapperPacket& reused = queue.push(1.0);
  EXPECT_FALSE(reused.has_detection());
  EXPECT_FALSE(reused.has_geometry());
}

TEST(PacketDelayQueue, SteadyUseKeepsItsCapacity) {
  PacketDelayQueue queue(8);
  for (int tick = 0; tick < 1000; ++tick) {
    for (int camera = 0; camera < 4; ++camera) queue.push(tick);
    while (queue.size() > 4) queue.pop();
  }
  EXPECT_EQ(queue.capacity(), 8u);
}

}  // namespace
}  // namespace susano::sim
