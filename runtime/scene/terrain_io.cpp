// Height fields and environment maps from files (OpenImageIO kept out of terrain.h).
#include <OpenImageIO/imageio.h>

#include "runtime/image.h"
#include "runtime/scene/terrain.h"

namespace rt {

Result<HeightFieldData> load_height_field(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Error{str("cannot read height field ", path, ": ", OIIO::geterror())};
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 2 || spec.height < 2 || spec.nchannels <= 0)
        return Error{str("height field ", path, ": ", spec.width, " x ", spec.height, " pixels, ", spec.nchannels,
                         " channels (need at least 2 x 2 and one channel)")};
    // The first channel as stored: heights are data, not colour (no sRGB decoding); OIIO maps integer
    // formats to [0, 1].
    std::vector<float> data(static_cast<size_t>(spec.width) * spec.height);
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, data.data()))
        return Error{str("cannot read height field ", path, ": ", in->geterror())};
    in->close();
    HeightFieldData h;
    h.name = path;
    h.width = spec.width;
    h.depth = spec.height;
    h.heights = std::move(data);
    GL_TRY(validate_height_field(h, path));
    return h;
}

Result<uint32_t> load_environment_map(Scene& scene, const std::string& path) {
    GL_TRY_ASSIGN(Image img, read_image(path));
    if (img.width < 2 || img.height < 1)
        return Error{str("environment map ", path, ": ", img.width, " x ", img.height, " pixels")};
    if (count_non_finite(img) > 0) return Error{str("environment map ", path, ": has non-finite pixels")};
    for (float v : img.rgba)
        if (v < 0.0f) return Error{str("environment map ", path, ": has negative radiance")};
    TextureData t;
    t.name = path;
    t.width = img.width;
    t.height = img.height;
    t.rgba = std::move(img.rgba);
    return scene.assets.add_texture(std::move(t));
}

}  // namespace rt
