#include "core/error.hpp"
#include "gpu_test_fixture.hpp"

TEST_F(GpuTest, CreatesAVulkan13DeviceWithTimestamps) {
    EXPECT_FALSE(gpu().info().name.empty());
    EXPECT_TRUE(gpu().info().chosen);
    EXPECT_GT(gpu().timestampValidBits(), 0u);
    EXPECT_GT(gpu().limits().timestampPeriod, 0.0f);
    EXPECT_TRUE(gpu().limits().timestampComputeAndGraphics);
}

// The frame labels every pass (VK_EXT_debug_utils); with the validation layers on, as in every GPU
// test, the extension is there, and misnested labels in any frame test would be reported errors.
TEST_F(GpuTest, PassLabelsAreOnWhereTheInstanceHasDebugUtils) {
    ASSERT_TRUE(gpu().validationEnabled());
    EXPECT_TRUE(gpu().debugLabels());
}

TEST(DeviceSelection, ListMarksExactlyOneChosenDevice) {
    const auto devices = glint::gpu::listDevices();
    ASSERT_FALSE(devices.empty());
    int chosen = 0;
    for (const auto& d : devices)
        chosen += d.chosen;
    EXPECT_EQ(chosen, 1);
}

TEST(DeviceSelection, OutOfRangeIndexIsAnInputError) {
    const auto devices = glint::gpu::listDevices();
    glint::gpu::ContextOptions options;
    options.deviceIndex = static_cast<int>(devices.size());
    EXPECT_THROW(glint::gpu::Context{options}, glint::InputError);
}
