// CSV reader and writer.
#include "io/csv.hpp"
#include <charconv>
#include <cmath>
#include <cstdlib>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

namespace {
std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

// Splits one record starting at `pos`; advances `pos` past its line end. Quoted fields may hold
// commas, doubled quotes and newlines (RFC 4180 §2).
std::vector<std::string> parse_record(const std::string& t, size_t& pos, const std::string& source, size_t line) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false, was_quoted = false;
    while (pos < t.size()) {
        const char c = t[pos];
        if (quoted) {
            if (c == '"') {
                if (pos + 1 < t.size() && t[pos + 1] == '"') { field += '"'; pos += 2; continue; }
                quoted = false; ++pos; continue;
            }
            field += c; ++pos; continue;
        }
        if (c == '"' && trim(field).empty()) { quoted = was_quoted = true; field.clear(); ++pos; continue; }
        if (c == ',') { fields.push_back(was_quoted ? field : trim(field)); field.clear(); was_quoted = false; ++pos; continue; }
        if (c == '\n' || c == '\r') {
            if (c == '\r' && pos + 1 < t.size() && t[pos + 1] == '\n') ++pos;
            ++pos;
            break;
        }
        field += c; ++pos;
    }
    if (quoted) data_error(source, "line " + std::to_string(line) + ": unterminated quoted field");
    fields.push_back(was_quoted ? field : trim(field));
    return fields;
}

std::string quote(const std::string& f) {
    if (f.find_first_of(",\"\n\r") == std::string::npos) return f;
    std::string q = "\"";
    for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}
}  // namespace

bool parse_number(const std::string& field, double& value) {
    const std::string f = trim(field);
    if (f.empty()) return false;
    if (f == "nan" || f == "NaN" || f == "NAN") { value = NAN; return true; }
    if (f == "inf" || f == "+inf" || f == "Inf") { value = INFINITY; return true; }
    if (f == "-inf" || f == "-Inf") { value = -INFINITY; return true; }
    const char* b = f.data();
    if (*b == '+') ++b;
    auto r = std::from_chars(b, f.data() + f.size(), value);
    return r.ec == std::errc() && r.ptr == f.data() + f.size();
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
    CsvTable t;
    t.source = source;
    size_t pos = 0, line = 0;
    // Metadata and blank lines before the header.
    while (pos < text.size()) {
        const size_t end = text.find('\n', pos);
        const std::string l = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        const std::string s = trim(l);
        if (!s.empty() && s[0] != '#') break;
        ++line;
        if (!s.empty()) {
            const std::string body = trim(s.substr(1));
            const size_t eq = body.find('=');
            if (eq != std::string::npos) t.metadata.emplace_back(trim(body.substr(0, eq)), trim(body.substr(eq + 1)));
        }
        pos = end == std::string::npos ? text.size() : end + 1;
    }
    if (pos >= text.size()) data_error(source, "no header row (empty CSV)");
    ++line;
    t.header = parse_record(text, pos, source, line);
    for (size_t i = 0; i < t.header.size(); ++i) {
        if (t.header[i].empty()) data_error(source, "header: column " + std::to_string(i + 1) + " has no name");
        for (size_t j = 0; j < i; ++j)
            if (t.header[j] == t.header[i]) data_error(source, "header: column '" + t.header[i] + "' appears twice");
    }
    while (pos < text.size()) {
        ++line;
        const size_t start = pos, first_line = line;
        auto rec = parse_record(text, pos, source, line);
        if (rec.size() == 1 && rec[0].empty()) continue;  // blank line
        if (trim(text.substr(start, 1)) == "#") continue;  // trailing comment
        if (rec.size() != t.header.size())
            data_error(source, "line " + std::to_string(line) + ": " + std::to_string(rec.size()) + " fields, header has " +
                                   std::to_string(t.header.size()) + " (ragged row)");
        t.rows.push_back(std::move(rec));
        t.lines.push_back(first_line);
    }
    return t;
}

CsvTable read_csv(const std::string& path) {
    const std::string bytes = read_input(path);
    CsvTable t = parse_csv(bytes, path == "-" ? "stdin" : path);
    t.sha256 = sha256_hex(bytes);
    return t;
}

bool CsvTable::has(const std::string& column) const {
    for (auto& h : header) if (h == column) return true;
    return false;
}

size_t CsvTable::index(const std::string& column) const {
    for (size_t i = 0; i < header.size(); ++i) if (header[i] == column) return i;
    data_error(source, "missing column '" + column + "'");
}

double CsvTable::number(size_t row, const std::string& column) const {
    const size_t c = index(column);
    double v;
    if (!parse_number(rows.at(row)[c], v))
        data_error(source, "line " + std::to_string(line_of(row)) + ", column '" + column + "': '" + rows[row][c] + "' is not a number");
    return v;
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
    std::vector<double> v(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) v[r] = number(r, column);
    return v;
}

const std::string& CsvTable::text(size_t row, const std::string& column) const { return rows.at(row)[index(column)]; }

std::string CsvTable::meta(const std::string& key) const {
    for (auto& [k, v] : metadata) if (k == key) return v;
    return "";
}

CsvWriter::CsvWriter(std::vector<std::string> columns) : columns_(std::move(columns)) {}
void CsvWriter::meta(const std::string& key, const std::string& value) { meta_.emplace_back(key, value); }
void CsvWriter::meta(const std::vector<std::pair<std::string, std::string>>& kv) { for (auto& p : kv) meta_.push_back(p); }

void CsvWriter::row(const std::vector<std::string>& fields) {
    if (fields.size() != columns_.size()) internal_error("CSV row has " + std::to_string(fields.size()) + " fields for " + std::to_string(columns_.size()) + " columns");
    for (size_t i = 0; i < fields.size(); ++i) { body_ += i ? "," : ""; body_ += quote(fields[i]); }
    body_ += '\n';
}

void CsvWriter::row(const std::vector<double>& values) {
    std::vector<std::string> f;
    f.reserve(values.size());
    for (double v : values) f.push_back(format_double(v));
    row(f);
}

std::string CsvWriter::str() const {
    std::string s;
    for (auto& [k, v] : meta_) {
        std::string value = v;
        for (auto& c : value) if (c == '\n' || c == '\r') c = ' ';
        s += "# " + k + "=" + value + "\n";
    }
    for (size_t i = 0; i < columns_.size(); ++i) { s += i ? "," : ""; s += quote(columns_[i]); }
    s += '\n';
    return s + body_;
}

void CsvWriter::commit(const std::string& target) const { write_output(target, str()); }

}  // namespace sizetopo::io
