// CPU test of the image files: EXR round trip with 32-bit float channels and the top row first.
#include "io/image_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace {

TEST(ImageIoTest, ExrRoundTripKeepsFloatsNamesAndRowOrder) {
    engine::ImageF image;
    image.width = 5;
    image.height = 3;
    image.channelNames = {"B", "G", "R", "mask"};
    image.channels = 4;
    for (int i = 0; i < image.width * image.height * image.channels; ++i)
        image.pixels.push_back(float(i) * 0.1234567f + (i % 3 == 0 ? 1e-7f : 1e6f));
    const std::string path = (std::filesystem::temp_directory_path() / "slc_image_io_test.exr").string();
    engine::writeExr(path, image);
    const engine::ImageF back = engine::readExr(path);
    std::remove(path.c_str());
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    ASSERT_EQ(back.channels, image.channels);
    for (const std::string& name : image.channelNames) {
        const int a = engine::channelIndex(image, name), b = engine::channelIndex(back, name);
        ASSERT_GE(b, 0) << name;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) EXPECT_EQ(back.at(x, y, b), image.at(x, y, a));  // bit-exact floats
    }
}

TEST(ImageIoTest, ErrorsNameTheFile) {
    try {
        engine::readExr("/nonexistent/dir/file.exr");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/file.exr"), std::string::npos);
    }
}

}  // namespace
