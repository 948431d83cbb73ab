#pragma once
// GPU time of one span of recorded commands, from a pair of timestamp queries.
#include <optional>

#include "stylrun/context.h"
#include "stylrun/vk_handle.h"

namespace stylrun {

class GpuTimer {
 public:
  explicit GpuTimer(const Context& ctx);

  // Record around the measured commands, outside any render pass. Both are no-ops on a queue
  // without timestamp support.
  void begin(VkCommandBuffer cmd);
  void end(VkCommandBuffer cmd);
  // After the command buffer finished: elapsed GPU milliseconds, or nullopt when the queue
  // cannot write timestamps or the span was not recorded.
  std::optional<double> milliseconds() const;

 private:
  const Context* ctx_;
  vk::QueryPool pool_;
  bool recorded_ = false;
};

}  // namespace stylrun
