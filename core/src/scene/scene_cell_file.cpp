#include "srs/scene/scene_cell_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "srs/error.hpp"
#include "srs/file_system.hpp"

namespace srs {

static_assert(std::endian::native == std::endian::little,
              ".srsc is little-endian; a big-endian port needs byte swapping here");

namespace {

constexpr char kMagic[8] = {'S', 'R', 'S', 'C', '\r', '\n', '\x1a', '\n'};
constexpr std::uint32_t kDescriptorLength = 64;

std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

class Writer {
  public:
    template <class T>
    void put(T value) {
        char b[sizeof(T)];
        std::memcpy(b, &value, sizeof(T));
        out_.append(b, sizeof(T));
    }
    void bytes(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }
    void string(const std::string& s) {
        put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
        out_ += s;
    }
    std::string& buffer() { return out_; }

  private:
    std::string out_;
};

class Reader {
  public:
    Reader(std::string_view bytes, std::string_view source) : in_(bytes), source_(source) {}
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(ErrorKind::Corrupt, std::string(source_) + ": " + what);
    }
    void need(std::size_t n, const char* what) const {
        if (in_.size() - pos_ < n)
            fail(std::string("truncated: ") + what + " needs " + std::to_string(n) +
                 " bytes at offset " + std::to_string(pos_) + ", " +
                 std::to_string(in_.size() - pos_) + " left");
    }
    template <class T>
    T get(const char* what) {
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, in_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    void copy(void* dst, std::size_t n, const char* what) {
        need(n, what);
        std::memcpy(dst, in_.data() + pos_, n);
        pos_ += n;
    }
    std::string string(const char* what) {
        const auto n = get<std::uint32_t>(what);
        need(n, what);
        std::string s(in_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    std::size_t remaining() const { return in_.size() - pos_; }
    std::size_t position() const { return pos_; }

  private:
    std::string_view in_;
    std::string_view source_;
    std::size_t pos_ = 0;
};

std::size_t bytesPerValue(DescriptorStorage storage) {
    switch (storage) {
        case DescriptorStorage::Float16:
            return 2;
        case DescriptorStorage::Int8:
            return 1;
        case DescriptorStorage::Float32:
            break;
    }
    return 4;
}

/// The descriptors in the cell's storage: float32 as they are, float16 (IEEE half) or
/// int8 round(x · 127); values already rounded to it (roundDescriptors) are kept exactly.
void writeDescriptors(Writer& w, const cv::Mat& descriptors, DescriptorStorage storage) {
    if (descriptors.empty())
        return;
    if (storage == DescriptorStorage::Float32) {
        for (int r = 0; r < descriptors.rows; ++r)
            w.bytes(descriptors.ptr<float>(r), kDescriptorLength * sizeof(float));
        return;
    }
    if (storage == DescriptorStorage::Float16) {
        cv::Mat half;
        descriptors.convertTo(half, CV_16F);
        for (int r = 0; r < half.rows; ++r)
            w.bytes(half.ptr(r), kDescriptorLength * 2);
        return;
    }
    std::vector<std::int8_t> row(kDescriptorLength);
    for (int r = 0; r < descriptors.rows; ++r) {
        const float* x = descriptors.ptr<float>(r);
        for (std::size_t d = 0; d < kDescriptorLength; ++d)
            row[d] = static_cast<std::int8_t>(
                std::clamp(std::nearbyint(x[d] * 127.0f), -127.0f, 127.0f));
        w.bytes(row.data(), row.size());
    }
}

cv::Mat readDescriptors(Reader& r, int rows, DescriptorStorage storage) {
    cv::Mat out(rows, static_cast<int>(kDescriptorLength), CV_32F);
    if (storage == DescriptorStorage::Float32) {
        for (int i = 0; i < rows; ++i)
            r.copy(out.ptr<float>(i), kDescriptorLength * sizeof(float), "descriptor");
        return out;
    }
    if (storage == DescriptorStorage::Float16) {
        cv::Mat half(rows, static_cast<int>(kDescriptorLength), CV_16F);
        for (int i = 0; i < rows; ++i)
            r.copy(half.ptr(i), kDescriptorLength * 2, "descriptor");
        half.convertTo(out, CV_32F);
        if (!cv::checkRange(out))
            r.fail("a float16 descriptor is not finite");
        return out;
    }
    std::vector<std::int8_t> row(kDescriptorLength);
    for (int i = 0; i < rows; ++i) {
        r.copy(row.data(), row.size(), "descriptor");
        float* x = out.ptr<float>(i);
        for (std::size_t d = 0; d < kDescriptorLength; ++d)
            x[d] = static_cast<float>(row[d]) / 127.0f;
    }
    return out;
}

}  // namespace

std::string serialiseSceneCell(const SceneCell& cell) {
    Writer w;
    w.bytes(kMagic, sizeof kMagic);
    w.put<std::uint32_t>(kSceneCellFormatVersion);
    w.put<std::uint64_t>(cell.parametersHash);
    w.string(cell.parametersJson);
    w.put<std::uint8_t>(
        static_cast<std::uint8_t>((cell.hasDepth ? 1 : 0) | (cell.greyscale ? 2 : 0)));
    w.put<std::int32_t>(cell.frameSize.width);
    w.put<std::int32_t>(cell.frameSize.height);
    w.put<std::int32_t>(cell.workingSize.width);  // since version 2
    w.put<std::int32_t>(cell.workingSize.height);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(cell.motion));             // since version 2
    w.put<std::uint8_t>(static_cast<std::uint8_t>(cell.descriptorStorage));  // since version 3
    for (std::uint8_t c = 0; c < 3; ++c) {
        const auto& m = cell.channels[c];
        if (!m.descriptors.empty() && (m.descriptors.rows != static_cast<int>(m.keypoints.size()) ||
                                       m.descriptors.cols != static_cast<int>(kDescriptorLength) ||
                                       m.descriptors.type() != CV_32F))
            throw Error(ErrorKind::Internal, "Scene matrix of channel " + std::to_string(c) +
                                                 ": descriptors must be N x 64 CV_32F");
        if (m.descriptors.empty() && !m.keypoints.empty())
            throw Error(ErrorKind::Internal, "Scene matrix without descriptors");
        w.put<std::uint8_t>(c);
        w.put<std::uint32_t>(static_cast<std::uint32_t>(m.keypoints.size()));
        w.put<std::uint32_t>(kDescriptorLength);
        for (const auto& k : m.keypoints) {
            w.put(k.x);
            w.put(k.y);
            w.put(k.dProx);
            w.put(k.scale);
            w.put(k.strength);
            w.put(k.orientation);
            w.put(k.laplacian);
        }
        writeDescriptors(w, m.descriptors, cell.descriptorStorage);
    }
    w.put<std::uint32_t>(static_cast<std::uint32_t>(cell.warnings.size()));
    for (const auto& s : cell.warnings)
        w.string(s);
    const std::uint64_t checksum = fnv1a(w.buffer());
    w.put(checksum);
    return std::move(w.buffer());
}

SceneCell deserialiseSceneCell(std::string_view bytes, std::string_view source) {
    Reader r(bytes, source);
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        r.fail("not an srs Scene cell file (bad magic)");
    char magic[8];
    r.copy(magic, sizeof magic, "magic");
    const auto version = r.get<std::uint32_t>("format version");
    if (version < 1 || version > kSceneCellFormatVersion)
        r.fail("format version " + std::to_string(version) + " is not supported (this srs reads " +
               std::to_string(kSceneCellFormatVersion) + ")");
    if (bytes.size() < r.position() + 8)
        r.fail("truncated: no room for the checksum");
    const auto body = bytes.substr(0, bytes.size() - 8);
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + body.size(), 8);
    if (fnv1a(body) != stored)
        r.fail("checksum mismatch: the file is truncated or damaged");

    SceneCell cell;
    cell.parametersHash = r.get<std::uint64_t>("parameters hash");
    cell.parametersJson = r.string("parameters JSON");
    const auto flags = r.get<std::uint8_t>("flags");
    if ((flags & ~3u) != 0)
        r.fail("unknown flags " + std::to_string(flags));
    cell.hasDepth = (flags & 1u) != 0;
    cell.greyscale = (flags & 2u) != 0;
    cell.frameSize.width = r.get<std::int32_t>("frame width");
    cell.frameSize.height = r.get<std::int32_t>("frame height");
    if (cell.frameSize.width < 0 || cell.frameSize.height < 0)
        r.fail("negative frame size");
    if (version >= 2) {
        cell.workingSize.width = r.get<std::int32_t>("working width");
        cell.workingSize.height = r.get<std::int32_t>("working height");
        if (cell.workingSize.width < 0 || cell.workingSize.height < 0)
            r.fail("negative working size");
        const auto motion = r.get<std::uint8_t>("sideways motion");
        if (motion > 2)
            r.fail("unknown sideways motion " + std::to_string(motion));
        cell.motion = static_cast<SidewaysMotion>(motion);
    } else {
        cell.workingSize = cell.frameSize;  // version 1: encoded as given, f1 then f2 moved right
        cell.motion = cell.hasDepth ? SidewaysMotion::Right : SidewaysMotion::Auto;
    }
    if (version >= 3) {
        const auto storage = r.get<std::uint8_t>("descriptor storage");
        if (storage > 2)
            r.fail("unknown descriptor storage " + std::to_string(storage));
        cell.descriptorStorage = static_cast<DescriptorStorage>(storage);
    }
    const std::size_t kRowBytes =
        6 * sizeof(float) + 1 + kDescriptorLength * bytesPerValue(cell.descriptorStorage);
    for (std::uint8_t c = 0; c < 3; ++c) {
        if (r.get<std::uint8_t>("channel id") != c)
            r.fail("channels out of order");
        const auto rows = r.get<std::uint32_t>("row count");
        if (r.get<std::uint32_t>("descriptor length") != kDescriptorLength)
            r.fail("descriptor length is not 64");
        if (rows > r.remaining() / kRowBytes)
            r.fail("row count " + std::to_string(rows) + " exceeds the file");
        auto& m = cell.channels[c];
        m.keypoints.resize(rows);
        for (auto& k : m.keypoints) {
            k.x = r.get<float>("x");
            k.y = r.get<float>("y");
            k.dProx = r.get<float>("d_prox");
            k.scale = r.get<float>("scale");
            k.strength = r.get<float>("strength");
            k.orientation = r.get<float>("orientation");
            k.laplacian = r.get<std::int8_t>("laplacian");
        }
        if (rows > 0)
            m.descriptors = readDescriptors(r, static_cast<int>(rows), cell.descriptorStorage);
    }
    const auto warnings = r.get<std::uint32_t>("warning count");
    if (warnings > r.remaining() / 4)
        r.fail("warning count exceeds the file");
    for (std::uint32_t i = 0; i < warnings; ++i)
        cell.warnings.push_back(r.string("warning"));
    if (r.remaining() != 8)
        r.fail("unexpected " + std::to_string(r.remaining() - 8) + " trailing bytes");
    return cell;
}

void writeSceneCell(const std::filesystem::path& file, const SceneCell& cell) {
    namespace fs = std::filesystem;
    const std::string bytes = serialiseSceneCell(cell);
    // A symlink is followed (its target is written); anything but a regular file
    // (a device, a FIFO, a folder) is refused rather than replaced; a file with
    // other hard links is written in place so that every name keeps seeing it.
    std::error_code ec;
    fs::path target = file;
    if (fs::is_symlink(fs::symlink_status(file, ec))) {
        target = fs::weakly_canonical(file, ec);
        if (ec || target.empty())
            throw Error(ErrorKind::Io, file.string() + ": cannot resolve the symbolic link");
    }
    const auto status = fs::status(target, ec);
    const bool exists = fs::exists(status);
    if (exists && !fs::is_regular_file(status))
        throw Error(ErrorKind::BadInput,
                    file.string() + ": not a regular file (" +
                        (fs::is_directory(status)        ? std::string("a folder")
                         : fs::is_character_file(status) ? std::string("a character device")
                         : fs::is_block_file(status)     ? std::string("a block device")
                         : fs::is_fifo(status)           ? std::string("a FIFO")
                         : fs::is_socket(status)         ? std::string("a socket")
                                                         : std::string("not a file")) +
                        "): refusing to replace it");
    auto writeTo = [&](const fs::path& path) {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(ErrorKind::Io, file.string() + ": cannot open for writing");
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out)
            throw Error(ErrorKind::Io, file.string() + ": write failed");
    };
    if (exists && fs::hard_link_count(target, ec) > 1 && !ec) {
        writeTo(target);
        return;
    }
    fs::path tmp = target;
    tmp += ".tmp";
    writeTo(tmp);
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(ErrorKind::Io, file.string() + ": cannot replace (" + ec.message() + ")");
    }
}

SceneCell readSceneCell(const std::filesystem::path& file) {
    requireRegularFile(file, "a Scene cell");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::Io, file.string() + ": cannot open (missing or unreadable)");
    std::ostringstream s;
    s << in.rdbuf();
    return deserialiseSceneCell(s.str(), file.string());
}

}  // namespace srs
