// RFC 4180 CSV with a header row and leading "# key=value" metadata (provenance) lines.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sizetopo::io {

/// A parsed CSV file; every accessor reports errors naming the file, column and row.
struct CsvTable {
    std::string source;   ///< file name for messages ("stdin" for -)
    std::string sha256;   ///< of the bytes read
    std::vector<std::pair<std::string, std::string>> metadata;  ///< "# key=value" lines, in order
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> lines;  ///< per row: its (first) line in the file, 1-based; messages say "line N"

    /// The file line of data row `row` (0-based), for messages; row + 1 when the table was not parsed.
    std::size_t line_of(std::size_t row) const { return row < lines.size() ? lines[row] : row + 1; }

    bool has(const std::string& column) const;
    /// Index of `column`; bad-data error "FILE: missing column 'X'" otherwise.
    size_t index(const std::string& column) const;
    /// The column parsed as numbers ("nan", "inf" accepted); errors name the file line.
    std::vector<double> numbers(const std::string& column) const;
    /// One cell as a number.
    double number(size_t row, const std::string& column) const;
    const std::string& text(size_t row, const std::string& column) const;
    /// Value of a metadata key, or "" when absent.
    std::string meta(const std::string& key) const;
};

/// Parses CSV text. Ragged rows, unterminated quotes and an absent header are bad-data errors.
CsvTable parse_csv(const std::string& text, const std::string& source);
/// Reads and parses a CSV file ("-": stdin).
CsvTable read_csv(const std::string& path);
/// Parses a whole field as a double, or returns false.
bool parse_number(const std::string& field, double& value);

/// Builds a CSV in memory and writes it atomically (or to stdout) on commit().
class CsvWriter {
public:
    explicit CsvWriter(std::vector<std::string> columns);
    void meta(const std::string& key, const std::string& value);
    void meta(const std::vector<std::pair<std::string, std::string>>& kv);
    /// A row of already formatted fields (quoted as RFC 4180 requires).
    void row(const std::vector<std::string>& fields);
    /// A row of numbers, formatted to round-trip exactly.
    void row(const std::vector<double>& values);
    std::string str() const;
    void commit(const std::string& target) const;
    const std::vector<std::string>& columns() const { return columns_; }
private:
    std::vector<std::string> columns_;
    std::vector<std::pair<std::string, std::string>> meta_;
    std::string body_;
};

}  // namespace sizetopo::io
