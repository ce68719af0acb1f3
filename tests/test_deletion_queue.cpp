#include "gpu/deletion_queue.h"

#include <gtest/gtest.h>

using facestyler::gpu::DeletionQueue;

TEST(DeletionQueue, RunsOnlyWhenItsFrameCompletes) {
  DeletionQueue q(2);
  int destroyed0 = 0, destroyed1 = 0;
  q.defer(0, [&] { ++destroyed0; });
  q.defer(1, [&] { ++destroyed1; });
  EXPECT_EQ(q.pending(), 2u);
  q.collect(1);
  EXPECT_EQ(destroyed0, 0);
  EXPECT_EQ(destroyed1, 1);
  q.collect(2);  // slot 0 again (frame numbers wrap)
  EXPECT_EQ(destroyed0, 1);
  EXPECT_EQ(q.pending(), 0u);
}

TEST(DeletionQueue, KeepsObjectsAliveUntilCollected) {
  DeletionQueue q(3);
  auto flag = std::make_shared<int>(5);
  std::weak_ptr<int> watch = flag;
  q.deferObject(2, std::move(flag));
  EXPECT_FALSE(watch.expired());
  q.collectAll();
  EXPECT_TRUE(watch.expired());
}

TEST(DeletionQueue, DestroysNewestFirst) {
  DeletionQueue q(1);
  std::string order;
  q.defer(0, [&] { order += "a"; });
  q.defer(0, [&] { order += "b"; });
  q.collect(0);
  EXPECT_EQ(order, "ba");
}
