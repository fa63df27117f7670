#include "srs/parameters/image_parameters.hpp"

namespace srs {

void describe(ImageParameters& p, FieldVisitor& v) {
    v.field("max_megapixels", p.maxMegapixels, 0.01, 1000.0,
            "images whose header claims more megapixels are refused before decoding");
    v.field("min_side", p.minSide, 32, 65536,
            "frames narrower or lower than this many pixels are refused (32: the pipeline's "
            "minimum)");
    v.field("max_memory_mb", p.maxMemoryMb, 256, 1048576,
            "scenes whose encoding would take more memory (estimated from the frame and "
            "working sizes and the workers, srs/scene/encoding_memory.hpp) are refused before "
            "any work");
    visitChoice(v, "damaged_jpeg", p.damagedJpeg, {"refuse", "warn"},
                "a JPEG whose data libjpeg reports as corrupt: refused, or decoded with a "
                "warning");
}

}  // namespace srs
