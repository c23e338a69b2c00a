// An ordered set of named parameters (numbers or text), stored as attributes of /parameters.
#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace sizetopo::io {

class H5In;
class H5Out;

class ParameterSet {
public:
    using Value = std::variant<double, std::string>;
    void set(const std::string& name, double v);
    void set(const std::string& name, const std::string& v);
    void set(const std::string& name, const char* v) { set(name, std::string(v)); }
    std::optional<double> number(const std::string& name) const;
    std::optional<std::string> text(const std::string& name) const;
    /// The value as text whatever its type ("" when absent).
    std::string as_text(const std::string& name) const;
    const std::vector<std::pair<std::string, Value>>& items() const { return items_; }
    bool empty() const { return items_.empty(); }
    /// Writes every parameter as an attribute of `group` (created if needed).
    void write(H5Out& out, const std::string& group) const;
    /// Reads the attributes of `group` (numbers stay numbers).
    static ParameterSet read(const H5In& in, const std::string& group);
private:
    std::vector<std::pair<std::string, Value>> items_;
};

}  // namespace sizetopo::io
