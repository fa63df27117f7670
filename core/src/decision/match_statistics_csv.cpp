#include "srs/decision/match_statistics_csv.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "srs/error.hpp"
#include "srs/file_system.hpp"

namespace srs {

namespace {

const char* const kColumns[9] = {"id",     "N%",     "Srho_x", "Srho_y", "Srho_z",
                                 "Ktau_x", "Ktau_y", "Ktau_z", "Gc"};

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitCells(std::string_view line) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        cells.push_back(trim(line.substr(start, comma == line.npos ? line.npos : comma - start)));
        if (comma == line.npos)
            break;
        start = comma + 1;
    }
    return cells;
}

int printedDecimals(std::string_view s) {
    const auto dot = s.find('.');
    if (dot == s.npos)
        return 0;
    int d = 0;
    for (std::size_t i = dot + 1; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
        ++d;
    return d;
}

}  // namespace

MatchStatisticsTable parseMatchStatisticsCsv(std::string_view text, std::string_view source) {
    const std::string src(source);
    MatchStatisticsTable table;
    std::vector<std::string_view> lines;
    {
        std::size_t start = 0;
        while (start < text.size()) {
            auto nl = text.find('\n', start);
            if (nl == text.npos)
                nl = text.size();
            lines.push_back(text.substr(start, nl - start));
            start = nl + 1;
        }
    }
    if (lines.empty() || trim(lines[0]).empty())
        throwBadInput(src +
                      ":1: empty file; expected the header "
                      "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z[,Gc]");
    auto header = splitCells(lines[0]);
    if (!header.empty() && header[0].substr(0, 3) == "\xEF\xBB\xBF")
        header[0].remove_prefix(3);
    const bool hasGc = header.size() == 9;
    if (header.size() != 8 && header.size() != 9)
        throwBadInput(src + ":1: the header has " + std::to_string(header.size()) +
                      " columns; expected id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z[,Gc]");
    for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] != kColumns[c])
            throwBadInput(src + ":1:" + std::to_string(c + 1) + ": header column \"" +
                          std::string(header[c]) + "\" should be \"" + kColumns[c] + "\"");
    }
    std::set<std::string> ids;
    for (std::size_t l = 1; l < lines.size(); ++l) {
        const std::string where = src + ":" + std::to_string(l + 1);
        if (trim(lines[l]).empty())
            continue;
        const auto cells = splitCells(lines[l]);
        if (cells.size() != header.size())
            throwBadInput(where + ": " + std::to_string(cells.size()) + " cells; the header has " +
                          std::to_string(header.size()));
        MatchStatisticRow row;
        row.referenceId = std::string(cells[0]);
        row.place = row.referenceId;
        if (row.referenceId.empty())
            throwBadInput(where + ":1: empty id");
        if (!ids.insert(row.referenceId).second)
            throwBadInput(where + ":1: duplicate id \"" + row.referenceId + "\"");
        double values[8] = {};
        // Both z cells empty: the scene has no depth (single frame), z is unavailable.
        const bool noZ = cells[4].empty() && cells[7].empty();
        if (noZ)
            row.available[2] = false;
        for (std::size_t c = 1; c < cells.size(); ++c) {
            if (noZ && (c == 4 || c == 7))
                continue;
            const std::string cellWhere =
                where + ":" + std::to_string(c + 1) + " (" + kColumns[c] + ")";
            const auto cell = cells[c];
            double v = 0.0;
            const auto* end = cell.data() + cell.size();
            const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
            if (cell.empty() || ec != std::errc() || ptr != end)
                throwBadInput(cellWhere + ": \"" + std::string(cell) + "\" is not a number");
            if (!std::isfinite(v))
                throwBadInput(cellWhere + ": \"" + std::string(cell) + "\" is not a finite number");
            if (c == 1 && (v < 0.0 || v > 100.0))
                throwBadInput(cellWhere + ": N% = " + std::string(cell) + " is outside [0, 100]");
            if (c >= 2 && c <= 7 && std::abs(v) > 1.0)
                throwBadInput(cellWhere + ": a rank correlation must lie in [-1, 1], got " +
                              std::string(cell));
            values[c - 1] = v;
        }
        row.nPercent = values[0];
        for (int i = 0; i < 3; ++i) {
            row.rho[i] = values[1 + i];
            row.tau[i] = values[4 + i];
        }
        row.gc = configurationScore(row.nPercent, row.rho, row.tau, row.available);
        std::optional<double> given;
        if (hasGc) {
            given = values[7];
            // rounding bound of eq 6.3 evaluated on printed (rounded) inputs
            auto half = [](std::string_view s) {
                return 0.5 * std::pow(10.0, -printedDecimals(s));
            };
            double meanSum = 0.0;
            const double k = noZ ? 2.0 : 3.0;
            for (int i = 0; i < 3; ++i)
                if (row.available[i])
                    meanSum += (row.rho[i] + row.tau[i]) / k;
            double tolerance = half(cells[8]) + std::abs(meanSum) / 200.0 * half(cells[1]);
            for (int c = 2; c <= 7; ++c)
                if (!(noZ && (c == 4 || c == 7)))
                    tolerance += row.nPercent / (200.0 * k) * half(cells[c]);
            tolerance += 1e-12;
            if (std::abs(*given - row.gc) > tolerance) {
                std::ostringstream msg;
                msg << where << ":9 (Gc): Gc = " << cells[8] << " disagrees with eq 6.3, "
                    << "N%/200·(mean ρ + mean τ) = " << row.gc << " (tolerance " << tolerance
                    << " from the printed precision)";
                throwBadInput(msg.str());
            }
        }
        table.rows.push_back(std::move(row));
        table.givenGc.push_back(given);
    }
    if (table.rows.empty())
        throwBadInput(src + ": the table has a header but no rows");
    return table;
}

MatchStatisticsTable readMatchStatisticsCsv(const std::filesystem::path& file) {
    // only a regular file of a sane size: a FIFO or /dev/zero would never end
    requireRegularFile(file, "a Π_s table");
    constexpr std::uintmax_t kMaxBytes = 256u << 20;
    std::error_code ec;
    if (const auto bytes = std::filesystem::file_size(file, ec); !ec && bytes > kMaxBytes)
        throwBadInput(file.string() + ": larger than 256 MB, not a Π_s table");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::Io, file.string() + ": cannot open (missing or unreadable)");
    std::ostringstream s;
    s << in.rdbuf();
    return parseMatchStatisticsCsv(s.str(), file.string());
}

std::string matchStatisticsToCsv(const std::vector<MatchStatisticRow>& rows) {
    std::ostringstream out;
    out.precision(10);
    out << "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z,Gc\n";
    for (const auto& r : rows) {
        out << r.referenceId << ',' << r.nPercent;
        for (int i = 0; i < 3; ++i) {
            out << ',';
            if (r.available[i])
                out << r.rho[i];
        }
        for (int i = 0; i < 3; ++i) {
            out << ',';
            if (r.available[i])
                out << r.tau[i];
        }
        out << ',' << r.gc << '\n';
    }
    return out.str();
}

}  // namespace srs
