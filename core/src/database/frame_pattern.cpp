#include "srs/database/frame_pattern.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <system_error>

#include "srs/error.hpp"

namespace srs {

namespace {

/// Backtracking glob match of p[pi..] against t[ti..]; `first` receives the
/// span of the first `*` of the pattern when `capturing`.
bool matchFrom(std::string_view p, std::size_t pi, std::string_view t, std::size_t ti,
               bool capturing, std::string* first) {
    while (pi < p.size()) {
        const char c = p[pi];
        if (c == '*') {
            // try every length, shortest first; a star never crosses '/'
            for (std::size_t n = 0; ti + n <= t.size(); ++n) {
                if (n > 0 && t[ti + n - 1] == '/')
                    break;
                if (matchFrom(p, pi + 1, t, ti + n, false, nullptr)) {
                    if (capturing && first != nullptr)
                        *first = std::string(t.substr(ti, n));
                    return true;
                }
            }
            return false;
        }
        if (ti >= t.size())
            return false;
        if (c == '?' ? t[ti] == '/' : t[ti] != c)
            return false;
        ++pi;
        ++ti;
    }
    return ti == t.size();
}

}  // namespace

bool isImageFile(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    static const char* const kImages[] = {".png", ".jpg", ".jpeg", ".ppm",  ".pgm",
                                          ".pnm", ".bmp", ".tif",  ".tiff", ".webp"};
    return std::any_of(std::begin(kImages), std::end(kImages),
                       [&](const char* e) { return ext == e; });
}

std::optional<std::string> globMatch(std::string_view pattern, std::string_view text) {
    std::string first;
    if (!matchFrom(pattern, 0, text, 0, pattern.find('*') != std::string_view::npos, &first))
        return std::nullopt;
    return first;
}

PatternScenes findPatternScenes(const std::filesystem::path& folder, const FramePattern& pattern) {
    if (pattern.first.empty() || pattern.first.find('*') == std::string::npos)
        throwBadInput("import pattern \"" + pattern.first +
                      "\": it needs a * for the scene's name");
    if (!pattern.second.empty() && pattern.second.find('*') == std::string::npos)
        throwBadInput("import pattern \"" + pattern.second +
                      "\": it needs a * for the scene's name");
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(ErrorKind::Io, folder.string() + ": no such folder");
    std::vector<std::filesystem::path> files;
    for (auto it = std::filesystem::recursive_directory_iterator(
             folder, std::filesystem::directory_options::skip_permission_denied, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && isImageFile(it->path()))
            files.push_back(it->path());
    }
    if (ec)
        throw Error(ErrorKind::Io,
                    folder.string() + ": cannot list the folder (" + ec.message() + ")");
    std::sort(files.begin(), files.end());

    PatternScenes out;
    std::map<std::string, std::filesystem::path> firsts, seconds;
    for (const auto& f : files) {
        const std::string relative = f.lexically_relative(folder).generic_string();
        const auto absolute = std::filesystem::absolute(f).lexically_normal();
        for (auto* role : {&firsts, &seconds}) {
            const std::string& glob = role == &firsts ? pattern.first : pattern.second;
            if (glob.empty())
                continue;
            const auto name = globMatch(glob, relative);
            if (!name)
                continue;
            if (name->empty()) {
                out.skipped.push_back(absolute.string() + ": the * of \"" + glob +
                                      "\" matched nothing (no scene name)");
            } else if (!role->emplace(*name, absolute).second) {
                out.skipped.push_back(absolute.string() + ": a second file for scene \"" + *name +
                                      "\" (kept " + role->at(*name).string() + ")");
            }
            break;  // a file is f1 or f2, never both
        }
    }
    for (const auto& [name, f1] : firsts) {
        if (pattern.second.empty()) {
            out.scenes.push_back({name, {f1}});
            continue;
        }
        const auto f2 = seconds.find(name);
        if (f2 == seconds.end()) {
            out.skipped.push_back(f1.string() + ": no f2 matching \"" + pattern.second +
                                  "\" for scene \"" + name + "\"");
            continue;
        }
        out.scenes.push_back({name, {f1, f2->second}});
    }
    for (const auto& [name, f2] : seconds)
        if (!firsts.count(name))
            out.skipped.push_back(f2.string() + ": no f1 matching \"" + pattern.first +
                                  "\" for scene \"" + name + "\"");
    return out;
}

}  // namespace srs
