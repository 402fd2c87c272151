#include "runtime/image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "shared/color.h"

namespace rt {
namespace {

std::string temp_name(const std::string& path) {
    // Same folder (so rename is atomic), unique per process, same extension (OIIO picks the format by it).
    std::filesystem::path p(path);
    std::string stem = p.stem().string(), ext = p.extension().string();
    return (p.parent_path() / (rt::str(".", stem, ".tmp", ::getpid()) + ext)).string();
}

Status finish(const std::string& tmp, const std::string& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;   // the rename's error is the one to report
        std::filesystem::remove(tmp, ignored);
        return Error{str("cannot write ", path, ": rename failed: ", ec.message())};
    }
    return {};
}

// Writes `pixels` (of `buffer_type`, converted to spec.format by OIIO) to `path` through a temporary file.
Status write_with(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc buffer_type, const void* pixels) {
    if (spec.width <= 0 || spec.height <= 0) return Error{str("cannot write ", path, ": empty image")};
    const std::string tmp = temp_name(path);
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) return Error{str("cannot write ", path, ": ", OIIO::geterror())};
    if (!out->open(tmp, spec)) {
        std::string why = out->geterror();
        return Error{str("cannot write ", path, ": ", why)};
    }
    bool ok = out->write_image(buffer_type, pixels);
    std::string why = ok ? "" : out->geterror();
    ok = out->close() && ok;
    if (!ok) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return Error{str("cannot write ", path, ": ", why.empty() ? out->geterror() : why)};
    }
    return finish(tmp, path);
}

Status check_finite(const Image& image, const std::string& path) {
    size_t n = count_non_finite(image);
    if (n) return Error{str("refusing to write ", path, ": the image holds ", n, " non-finite values")};
    return {};
}

}  // namespace

size_t count_non_finite(const Image& image) {
    size_t n = 0;
    for (float v : image.rgba) n += !std::isfinite(v);
    return n;
}

Status write_exr(const Image& image, const std::string& path, ExrPrecision precision) {
    GL_TRY(check_finite(image, path));
    OIIO::ImageSpec spec(image.width, image.height, 4,
                         precision == ExrPrecision::half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    return write_with(path, spec, OIIO::TypeDesc::FLOAT, image.rgba.data());
}

Status write_png(const Image& image, const std::string& path, float exposure_stops) {
    GL_TRY(check_finite(image, path));
    std::vector<unsigned char> px(image.pixel_count() * 4);
    const float scale = std::exp2(exposure_stops);
    for (size_t i = 0; i < image.pixel_count(); ++i) {
        glm::vec3 c(image.rgba[i * 4 + 0], image.rgba[i * 4 + 1], image.rgba[i * 4 + 2]);
        glm::vec3 d = shared::display_encode(c * scale);
        for (int k = 0; k < 3; ++k) px[i * 4 + k] = static_cast<unsigned char>(std::lround(d[k] * 255.0f));
        px[i * 4 + 3] = 255;
    }
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    return write_with(path, spec, OIIO::TypeDesc::UINT8, px.data());
}

Status write_png_display(const Image& image, const std::string& path) {
    GL_TRY(check_finite(image, path));
    std::vector<unsigned char> px(image.pixel_count() * 4);
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = static_cast<unsigned char>(std::lround(std::clamp(image.rgba[i], 0.0f, 1.0f) * 255.0f));
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    return write_with(path, spec, OIIO::TypeDesc::UINT8, px.data());
}

Result<Image> read_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Error{str("cannot read image ", path, ": ", OIIO::geterror())};
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return Error{str("cannot read image ", path, ": empty image")};
    std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
        return Error{str("cannot read image ", path, ": ", in->geterror())};
    const bool srgb = spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16
                          ? spec.get_string_attribute("oiio:ColorSpace", "sRGB") != "Linear"
                          : false;
    in->close();
    Image img(spec.width, spec.height);
    const int nc = spec.nchannels;
    for (size_t i = 0; i < img.pixel_count(); ++i) {
        float c[4] = {0, 0, 0, 1};
        for (int k = 0; k < std::min(nc, 4); ++k) c[k] = data[i * nc + k];
        if (nc == 1) c[1] = c[2] = c[0];
        if (nc == 2) { c[3] = c[1]; c[1] = c[2] = c[0]; }
        if (srgb)
            for (int k = 0; k < 3; ++k) c[k] = shared::srgb_to_linear(c[k]);
        for (int k = 0; k < 4; ++k) img.rgba[i * 4 + k] = c[k];
    }
    return img;
}

}  // namespace rt
