#include "srs/evaluation/manifest.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "srs/error.hpp"
#include "srs/file_system.hpp"
#include "srs/parameters.hpp"

namespace srs {

namespace {

using nlohmann::json;

std::string readFile(const std::filesystem::path& file) {
    requireRegularFile(file, "a manifest");  // a FIFO would block the read forever
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throwBadInput(file.string() + ": cannot open the manifest (missing or unreadable)");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

json parseText(std::string_view text, const std::filesystem::path& file) {
    requireNoNulBytes(text, file.string());
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e99999)
        throwBadInput(file.string() + ": not valid JSON: " + e.what());
    }
}

void checkKeys(const json& object, const std::set<std::string>& allowed, const std::string& where) {
    if (!object.is_object())
        throwBadInput(where + ": expected an object");
    for (const auto& [key, value] : object.items()) {
        if (allowed.count(key) == 0) {
            std::string list;
            for (const auto& k : allowed)
                list += (list.empty() ? "" : ", ") + k;
            throwBadInput(where + ": unknown key \"" + key + "\" (allowed: " + list + ")");
        }
    }
}

std::string requireString(const json& object, const char* key, const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_string() || it->get<std::string>().empty())
        throwBadInput(where + ": \"" + key + "\" must be a non-empty string");
    return it->get<std::string>();
}

std::filesystem::path resolve(const std::filesystem::path& manifest, const std::string& relative,
                              const std::string& where) {
    std::filesystem::path p = relative;
    if (p.is_relative())
        p = manifest.parent_path() / p;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        throwBadInput(where + ": missing file " + p.string());
    return p.lexically_normal();
}

std::vector<std::filesystem::path> frames(const json& entry, const std::filesystem::path& file,
                                          const std::string& where) {
    const auto it = entry.find("frames");
    if (it == entry.end() || !it->is_array() || it->empty() || it->size() > 2)
        throwBadInput(where + ": \"frames\" must list one or two image files");
    std::vector<std::filesystem::path> out;
    for (const auto& f : *it) {
        if (!f.is_string())
            throwBadInput(where + ": \"frames\" entries must be strings");
        out.push_back(resolve(file, f.get<std::string>(), where));
    }
    return out;
}

/// The part references and tests share: the allowed keys, a unique id, the
/// frames. `where` becomes "<position> (<id>)" for the caller's messages.
ManifestScene readScene(const json& entry, const std::set<std::string>& keys,
                        const std::filesystem::path& file, const std::string& position,
                        std::set<std::string>& ids, std::string& where) {
    where = position;
    checkKeys(entry, keys, where);
    ManifestScene s;
    s.id = requireString(entry, "id", where);
    where += " (" + s.id + ")";
    if (!ids.insert(s.id).second)
        throwBadInput(where + ": duplicate id \"" + s.id + "\"");
    s.frames = frames(entry, file, where);
    return s;
}

}  // namespace

const ManifestScene* RecognitionManifest::reference(const std::string& id) const {
    for (const auto& r : references)
        if (r.id == id)
            return &r;
    return nullptr;
}

std::vector<std::string> RecognitionManifest::expectedPlaces(const ManifestScene& test) const {
    std::vector<std::string> places;
    for (const auto& id : test.expect)
        if (const auto* r = reference(id))
            places.push_back(r->place);
    return places;
}

static RecognitionManifest recognitionManifestUnchecked(std::string_view text,
                                                        const std::filesystem::path& file) {
    const json j = parseText(text, file);
    const std::string src = file.string();
    checkKeys(j, {"name", "kind", "description", "source", "references", "tests", "parameters"},
              src);
    if (j.value("kind", std::string()) != "recognition")
        throwBadInput(src + ": \"kind\" must be \"recognition\" (got \"" +
                      j.value("kind", std::string()) + "\")");
    RecognitionManifest m;
    m.file = file;
    m.name = j.value("name", file.parent_path().filename().string());
    if (const auto p = j.find("parameters"); p != j.end()) {
        if (!p->is_object())
            throwBadInput(src + ": \"parameters\" must be an object");
        m.parametersJson = p->dump();
    }
    std::set<std::string> ids;
    const auto refs = j.find("references");
    if (refs == j.end() || !refs->is_array() || refs->empty())
        throwBadInput(src + ": \"references\" must be a non-empty array");
    for (std::size_t i = 0; i < refs->size(); ++i) {
        const auto& r = (*refs)[i];
        std::string where;
        ManifestScene s = readScene(r, {"id", "frames", "place"}, file,
                                    src + ": references[" + std::to_string(i) + "]", ids, where);
        s.place = r.contains("place") ? requireString(r, "place", where) : s.id;
        m.references.push_back(std::move(s));
    }
    const auto tests = j.find("tests");
    if (tests != j.end()) {
        if (!tests->is_array())
            throwBadInput(src + ": \"tests\" must be an array");
        for (std::size_t i = 0; i < tests->size(); ++i) {
            const auto& t = (*tests)[i];
            std::string where;
            ManifestScene s = readScene(t, {"id", "frames", "expect"}, file,
                                        src + ": tests[" + std::to_string(i) + "]", ids, where);
            if (!t.contains("expect"))
                throwBadInput(where + ": \"expect\" is required (null for a negative)");
            const auto& e = t["expect"];
            if (e.is_string()) {
                s.expect.push_back(e.get<std::string>());
            } else if (e.is_array()) {
                for (const auto& x : e) {
                    if (!x.is_string())
                        throwBadInput(where + ": \"expect\" entries must be reference ids");
                    s.expect.push_back(x.get<std::string>());
                }
                if (s.expect.empty())
                    throwBadInput(where + ": \"expect\" is an empty list; use null for a negative");
            } else if (!e.is_null()) {
                throwBadInput(where +
                              ": \"expect\" must be a reference id, a list of ids, or null");
            }
            for (const auto& id : s.expect)
                if (m.reference(id) == nullptr)
                    throwBadInput(where + ": \"expect\" names \"" + id +
                                  "\", which is not a reference");
            m.tests.push_back(std::move(s));
        }
    }
    return m;
}

static DepthManifest depthManifestUnchecked(std::string_view text,
                                            const std::filesystem::path& file) {
    const json j = parseText(text, file);
    const std::string src = file.string();
    checkKeys(j, {"name", "kind", "description", "source", "pairs"}, src);
    if (j.value("kind", std::string()) != "depth")
        throwBadInput(src + ": \"kind\" must be \"depth\"");
    DepthManifest m;
    m.file = file;
    m.name = j.value("name", std::string());
    const auto pairs = j.find("pairs");
    if (pairs == j.end() || !pairs->is_array() || pairs->empty())
        throwBadInput(src + ": \"pairs\" must be a non-empty array");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < pairs->size(); ++i) {
        const auto& p = (*pairs)[i];
        std::string where = src + ": pairs[" + std::to_string(i) + "]";
        checkKeys(p, {"id", "frames", "disparity", "disparity_scale", "invalid_value"}, where);
        DepthPair d;
        d.id = requireString(p, "id", where);
        where += " (" + d.id + ")";
        if (!ids.insert(d.id).second)
            throwBadInput(where + ": duplicate id");
        d.frames = frames(p, file, where);
        if (d.frames.size() != 2)
            throwBadInput(where + ": a depth pair needs two frames");
        d.disparity = resolve(file, requireString(p, "disparity", where), where);
        d.disparityScale = p.value("disparity_scale", 1.0);
        d.invalidValue = p.value("invalid_value", 0.0);
        if (!(d.disparityScale > 0))
            throwBadInput(where + ": \"disparity_scale\" must be positive");
        m.pairs.push_back(std::move(d));
    }
    return m;
}

// A value of the wrong type (a string where a number belongs, ...) is named with the file.
RecognitionManifest readRecognitionManifest(const std::filesystem::path& file) {
    return recognitionManifestFromJson(readFile(file), file);
}

RecognitionManifest recognitionManifestFromJson(std::string_view text,
                                                const std::filesystem::path& file) {
    try {
        return recognitionManifestUnchecked(text, file);
    } catch (const json::exception& e) {
        throwBadInput(file.string() + ": " + e.what());
    }
}

DepthManifest readDepthManifest(const std::filesystem::path& file) {
    return depthManifestFromJson(readFile(file), file);
}

DepthManifest depthManifestFromJson(std::string_view text, const std::filesystem::path& file) {
    try {
        return depthManifestUnchecked(text, file);
    } catch (const json::exception& e) {
        throwBadInput(file.string() + ": " + e.what());
    }
}

Parameters encodingParametersOf(const RecognitionManifest& manifest, const Parameters& base) {
    return manifest.parametersJson.empty()
               ? base
               : parametersFromJson(manifest.parametersJson, manifest.file.string(), base);
}

}  // namespace srs
