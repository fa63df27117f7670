#include "cli_common.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "srs/error.hpp"
#include "srs/open_database_files.hpp"
#include "srs/session/time_left.hpp"

namespace srs::cli {

Parameters parametersFromOption(const std::string& paramsFile) {
    if (paramsFile.empty())
        return Parameters{};
    return loadParameters(paramsFile);
}

CLI::Validator seedValidator() {
    return CLI::Validator(
        [](std::string& text) {
            std::uint64_t value = 0;
            const char* end = text.data() + text.size();
            const auto parsed = std::from_chars(text.data(), end, value);
            if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
                if (parsed.ec == std::errc() && parsed.ptr == end)
                    return std::string();
                return "a seed is at most 18446744073709551615 (2^64 - 1), not \"" + text + "\"";
            }
            return "a seed is a non-negative integer, not \"" + text + "\"";
        },
        "UINT");
}

std::string hexOf(std::uint64_t value) {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(value));
    return b;
}

void writeTextFile(const std::filesystem::path& file, const std::string& text) {
    requireNotDatabaseTarget(file);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
        throw Error(ErrorKind::Io, file.string() + ": cannot open for writing");
    out << text;
    if (!out)
        throw Error(ErrorKind::Io, file.string() + ": write failed");
}

void addJsonOption(CLI::App* sub, JsonOption& json, const std::string& what) {
    json.option = sub->add_option("--json", json.file,
                                  what + " as JSON: into this file, or on stdout (no file, or -)")
                      ->expected(0, 1);
}

void emitJson(const std::string& json, const std::string& file, std::ostream& report) {
    if (file.empty() || file == "-") {
        std::cout << json << '\n';
        return;
    }
    writeTextFile(file, json + "\n");
    report << "json: " << file << '\n';
}

ProgressLine::ProgressLine(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total) {}

void ProgressLine::update(std::size_t done) {
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && done < total_ && now - lastShown_ < std::chrono::milliseconds(200))
        return;
    lastShown_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::string line = label_ + ": " + progressText(done, total_, elapsed);
    if (const auto left = secondsLeft(done, total_, elapsed); left && *left > 60.0)
        line += " (Ctrl-C stops)";
    const std::size_t width = line.size();
    if (line.size() < width_)
        line.append(width_ - line.size(), ' ');
    width_ = width;
    std::cerr << '\r' << line << std::flush;
    shown_ = true;
}

ProgressLine::~ProgressLine() {
    if (shown_)
        std::cerr << '\n';
}

}  // namespace srs::cli
