#include "io/image_io.h"

#include "io/output_files.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <stb_image_write.h>

#include <cstring>
#include <stdexcept>

namespace engine {

namespace {
// An OpenEXR output stream into memory, so the file itself is written all or nothing (output_files.h).
class MemoryStream final : public Imf::OStream {
public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        if (mPosition + std::size_t(n) > mBytes.size()) mBytes.resize(mPosition + std::size_t(n));
        std::memcpy(&mBytes[mPosition], c, std::size_t(n));
        mPosition += std::size_t(n);
    }
    std::uint64_t tellp() override { return mPosition; }
    void seekp(std::uint64_t position) override { mPosition = std::size_t(position); }
    const std::string& bytes() const { return mBytes; }

private:
    std::string mBytes;
    std::size_t mPosition = 0;
};
}  // namespace

std::string encodeExr(const std::string& path, const ImageF& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
        image.channelNames.size() != std::size_t(image.channels))
        throw std::runtime_error("cannot write '" + path + "': empty image or channel names missing");
    MemoryStream stream;
    try {
        Imf::Header header(image.width, image.height);
        header.lineOrder() = Imf::INCREASING_Y;  // top row first
        for (const std::string& name : image.channelNames) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
        Imf::FrameBuffer frame;
        const std::size_t pixelStride = sizeof(float) * std::size_t(image.channels);
        for (int c = 0; c < image.channels; ++c) {
            char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data() + c));
            frame.insert(image.channelNames[std::size_t(c)],
                         Imf::Slice(Imf::FLOAT, base, pixelStride, pixelStride * std::size_t(image.width)));
        }
        {
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(frame);
            file.writePixels(image.height);
        }  // the destructor writes the line offset table
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot encode EXR '" + path + "': " + e.what());
    }
    return stream.bytes();
}

void writeExr(const std::string& path, const ImageF& image) { writeOutputFile(path, encodeExr(path, image)); }

ImageF readExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        ImageF image;
        image.width = window.max.x - window.min.x + 1;
        image.height = window.max.y - window.min.y + 1;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
            image.channelNames.push_back(it.name());
        image.channels = int(image.channelNames.size());
        image.pixels.assign(std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels), 0.0f);
        Imf::FrameBuffer frame;
        const std::size_t pixelStride = sizeof(float) * std::size_t(image.channels);
        const std::size_t rowStride = pixelStride * std::size_t(image.width);
        for (int c = 0; c < image.channels; ++c) {
            char* base = reinterpret_cast<char*>(image.pixels.data() + c) -
                         std::ptrdiff_t(window.min.x) * std::ptrdiff_t(pixelStride) -
                         std::ptrdiff_t(window.min.y) * std::ptrdiff_t(rowStride);
            frame.insert(image.channelNames[std::size_t(c)], Imf::Slice(Imf::FLOAT, base, pixelStride, rowStride));
        }
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot read EXR '" + path + "': " + e.what());
    }
}

std::string encodePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
    if (rgba.size() != std::size_t(width) * std::size_t(height) * 4)
        throw std::runtime_error("cannot write '" + path + "': pixel buffer does not match the size");
    std::string bytes;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, width, height, 4, rgba.data(), width * 4))
        throw std::runtime_error("cannot write PNG '" + path + "': encoding failed");
    return bytes;
}

void writePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
    writeOutputFile(path, encodePng(path, width, height, rgba));
}

int channelIndex(const ImageF& image, const std::string& name) {
    for (std::size_t i = 0; i < image.channelNames.size(); ++i)
        if (image.channelNames[i] == name) return int(i);
    return -1;
}

}  // namespace engine
