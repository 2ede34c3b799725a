// The region checks of the transfer commands (vulkan/transfer_commands.h) and ResolveRange on
// regions whose fields are near the top of their types: sums such as baseArrayLayer +
// layerCount or bufferOffset + the region's bytes must not wrap around and pass, or a copy
// would run far outside its image or buffer. Each such region is refused naming its rule.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "vulkan/buffer.h"
#include "vulkan/format_map.h"
#include "vulkan/image.h"
#include "vulkan/transfer_commands.h"

namespace vksim::icd {
namespace {

constexpr uint32_t kMax32 = std::numeric_limits<uint32_t>::max();
constexpr uint64_t kMax64 = std::numeric_limits<uint64_t>::max();

class TransferChecksTest : public ::testing::Test {
 protected:
  TransferChecksTest()
      : image_(Info(), *FormatOf(VK_FORMAT_R8G8B8A8_UNORM)), buffer_(4096, VK_BUFFER_USAGE_TRANSFER_SRC_BIT) {
    memory_.resize(static_cast<size_t>(image_.size()));
    image_.Bind(memory_.data());
    buffer_memory_.resize(4096);
    buffer_.Bind(buffer_memory_.data());
  }

  static VkImageCreateInfo Info() {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = VK_FORMAT_R8G8B8A8_UNORM;
    info.extent = {8, 8, 1};
    info.mipLevels = 3;
    info.arrayLayers = 4;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    return info;
  }

  static VkBufferImageCopy Valid() {
    VkBufferImageCopy r{};
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    r.imageExtent = {8, 8, 1};
    return r;
  }

  static void ExpectRefused(const std::string& why) {
    EXPECT_NE(why.find("VUID-"), std::string::npos) << "accepted, or refused without naming a rule: " << why;
  }

  std::vector<std::byte> memory_, buffer_memory_;
  Image image_;
  Buffer buffer_;
};

TEST_F(TransferChecksTest, AValidRegionPasses) {
  EXPECT_EQ(CheckBufferImageCopy(buffer_, image_, Valid()), "");
  VkImageCopy copy{{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 4}, {}, {VK_IMAGE_ASPECT_COLOR_BIT, 1, 0, 4}, {}, {4, 4, 1}};
  EXPECT_EQ(CheckImageCopy(image_, image_, copy), "");
}

TEST_F(TransferChecksTest, LayerSumsThatWrapAreRefused) {
  VkBufferImageCopy r = Valid();
  r.imageSubresource.baseArrayLayer = kMax32;
  r.imageSubresource.layerCount = 2;  // kMax32 + 2 wraps to 1
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 2, kMax32 - 1};
  ExpectRefused(ResolveRange(image_, &range));
  range = {VK_IMAGE_ASPECT_COLOR_BIT, 2, kMax32 - 1, 0, 1};  // 2 + kMax32 - 1 wraps to 0
  ExpectRefused(ResolveRange(image_, &range));
}

TEST_F(TransferChecksTest, OffsetAndExtentSumsThatWrapAreRefused) {
  VkBufferImageCopy r = Valid();
  r.imageOffset = {1, 0, 0};
  r.imageExtent = {kMax32, 8, 1};  // 1 + kMax32 wraps to 0
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
  r = Valid();
  r.imageOffset = {0, 0, 0};
  r.imageExtent = {8, 8, kMax32};
  r.imageSubresource.layerCount = 1;
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
  VkImageCopy copy{{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {1, 0, 0}, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {}, {kMax32, 1, 1}};
  ExpectRefused(CheckImageCopy(image_, image_, copy));
}

TEST_F(TransferChecksTest, BufferOffsetsThatWrapAreRefused) {
  VkBufferImageCopy r = Valid();
  r.bufferOffset = kMax64 - 15;  // + 256 bytes wraps to 240
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
  r = Valid();
  r.bufferRowLength = kMax32;  // a row pitch of 16 GiB: far past the buffer
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
  r = Valid();
  r.bufferImageHeight = kMax32;
  r.imageSubresource.layerCount = 2;
  ExpectRefused(CheckBufferImageCopy(buffer_, image_, r));
}

TEST_F(TransferChecksTest, BlitOffsetsThatOverflowAreRefused) {
  VkImageBlit blit{{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                   {{std::numeric_limits<int32_t>::min(), 0, 0}, {std::numeric_limits<int32_t>::max(), 8, 1}},
                   {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                   {{0, 0, 0}, {8, 8, 1}}};
  ExpectRefused(CheckBlit(image_, image_, blit, VK_FILTER_NEAREST));
}

}  // namespace
}  // namespace vksim::icd
