#include "stylrun/gpu_timer.h"

#include <cstdint>

#include "stylrun/error.h"

namespace stylrun {

GpuTimer::GpuTimer(const Context& ctx) : ctx_(&ctx) {
  if (!ctx.timestamps_supported()) return;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  VkQueryPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool), "vkCreateQueryPool");
  pool_ = vk::QueryPool(ctx.device(), pool);
}

void GpuTimer::begin(VkCommandBuffer cmd) {
  if (!pool_) return;
  // Queries must be reset before each use; doing it in the same command buffer avoids
  // requiring hostQueryReset (core only in 1.2).
  vkCmdResetQueryPool(cmd, pool_.get(), 0, 2);
  // TOP_OF_PIPE/BOTTOM_OF_PIPE bracket all work recorded between the two writes.
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_.get(), 0);
  recorded_ = false;
}

void GpuTimer::end(VkCommandBuffer cmd) {
  if (!pool_) return;
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), 1);
  recorded_ = true;
}

std::optional<double> GpuTimer::milliseconds() const {
  if (!pool_ || !recorded_) return std::nullopt;
  uint64_t ticks[2] = {0, 0};
  vk_check(vkGetQueryPoolResults(ctx_->device(), pool_.get(), 0, 2, sizeof(ticks), ticks,
                                 sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
           "vkGetQueryPoolResults");
  // Only timestampValidBits are meaningful; the difference is taken modulo that width so a
  // counter wrap between the two writes still gives the right span.
  const uint32_t bits = ctx_->timestamp_valid_bits();
  const uint64_t mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  const uint64_t elapsed = ((ticks[1] & mask) - (ticks[0] & mask)) & mask;
  return static_cast<double>(elapsed) * ctx_->timestamp_period_ns() * 1e-6;
}

}  // namespace stylrun
