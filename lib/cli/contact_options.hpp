// The contact model's command-line options, declared from dem::contact_option_table() (one row
// per option: name, member, default, help), and the material options beside them. deposit and
// collide both use it, so their option names, help and parsing are the same by construction.
#pragma once
#include <CLI/CLI.hpp>
#include <deque>
#include <string>
#include <utility>

#include "dem/contact_options.hpp"
#include "dem/material.hpp"

namespace sizetopo::cli {

class ContactCommandLine {
public:
    /// Declares every row of the table on `app` (in option group `group`; "" : the default
    /// group), bound to `options`, whose values are the defaults help shows for `tool`.
    ContactCommandLine(CLI::App& app, dem::ContactOptions& options, dem::ContactTool tool, const std::string& group = "");
    /// After parsing: the enumerated options' words into the options (usage errors as
    /// dem::parse_rupture and its siblings give them).
    void resolve() const;

private:
    dem::ContactOptions& options_;
    std::deque<std::pair<const dem::ContactOptionRow*, std::string>> words_;  ///< stable addresses for CLI11
};

/// --E, --nu, --gamma, --rho of `material` (help shows its current values as defaults).
void add_material_options(CLI::App& app, dem::Material& material, const std::string& group = "");

}  // namespace sizetopo::cli
