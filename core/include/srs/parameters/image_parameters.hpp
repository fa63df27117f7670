#pragma once
// What srs accepts as an image (beyond the thesis; docs/reliability.md): the
// checks run on the file's header and data before anything is encoded.
#include "srs/parameters/field_visitor.hpp"

namespace srs {

/// What a damaged JPEG (libjpeg's "Corrupt JPEG data" warnings) gets.
enum class DamagedJpeg {
    Refuse,  ///< an error naming the file and libjpeg's message (default)
    Warn,    ///< decoded as libjpeg can, with a warning recorded in the encoding
};

struct ImageParameters {
    double maxMegapixels = 50.0;  ///< larger images are refused from their header, undecoded
    int minSide = 32;             ///< frames narrower or lower than this are refused
    int maxMemoryMb = 8192;       ///< scenes whose encoding would take more are refused
    DamagedJpeg damagedJpeg = DamagedJpeg::Refuse;
};

void describe(ImageParameters& p, FieldVisitor& v);

}  // namespace srs
