// The contact-option table (contact_options.hpp) and describe(), which prints it.
#include "dem/contact_options.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"

namespace sizetopo::dem {

namespace {

using Kind = ContactOptionRow::Kind;

std::string fmt17(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}
std::string fmt_short(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

ContactOptionRow slot(const char* name, std::string ContactOptions::*member, const char* help, const char* note = "") {
    ContactOptionRow r{name, name, name, Kind::slot, help, ""};
    r.keyword = member;
    r.choices = note;
    return r;
}
ContactOptionRow number(const char* option, const char* record_key, const char* describe_key, double ContactOptions::*member,
                        const char* help, const char* default_text = "", Kind kind = Kind::number) {
    ContactOptionRow r{option, record_key, describe_key, kind, help, default_text};
    r.number = member;
    return r;
}
template <auto Parse, auto Member>
ContactOptionRow choice(const char* option, const char* key, const char* help, const char* choices) {
    ContactOptionRow r{option, key, key, Kind::choice, help, ""};
    r.choice_text = [](const ContactOptions& o) { return std::string(to_string(o.*Member)); };
    r.choice_parse = [](ContactOptions& o, const std::string& s) { o.*Member = Parse(s); };
    r.choices = choices;
    return r;
}

std::vector<ContactOptionRow> make_table() {
    std::vector<ContactOptionRow> t;
    t.push_back(slot("normal", &ContactOptions::normal, "normal model"));
    t.push_back(slot("damping", &ContactOptions::damping, "normal damping model"));
    t.push_back(slot("sliding", &ContactOptions::sliding, "sliding model"));
    t.push_back(slot("twisting", &ContactOptions::twisting, "twisting model"));
    t.push_back(slot("rolling", &ContactOptions::rolling, "rolling model", "sds is LAMMPS's rolling sds"));
    t.push_back(choice<parse_rupture, &ContactOptions::rupture>(
        "rupture", "rupture", "JKR rupture point", "marshall (delta = -delta_C) | lammps (the force minimum)"));
    t.push_back(choice<parse_sliding_limit, &ContactOptions::sliding_limit>(
        "sliding-limit", "sliding_limit", "sliding limit",
        "marshall (mu|F_ne + 2F_C|, Marshall 2009 eq. 43) | seed (the seed's printed Eq. 2)"));
    t.push_back(choice<parse_rolling_velocity, &ContactOptions::rolling_velocity>(
        "rolling-velocity", "rolling_velocity", "rolling velocity", "marshall (Kuhn-Bagi) | wang (LAMMPS)"));
    t.push_back(choice<parse_lever_arm, &ContactOptions::lever_arm>(
        "lever-arm", "lever_arm", "lever arm",
        "radius (r) | contact-point (r - delta/2) | lammps (r in the contact velocity, r - delta/2 in the torques)"));
    t.push_back(number("twisting-prefactor", "twisting_prefactor", "twisting_prefactor", &ContactOptions::twisting_prefactor,
                       "c of M_t,crit = c a F_s,crit", "3 pi/16; LAMMPS 2/3"));
    t.push_back(number("mu", "mu", "friction", &ContactOptions::friction, "sliding friction mu_f"));
    t.push_back(number("alpha", "alpha", "damping_alpha", &ContactOptions::damping_alpha,
                       "normal damping alpha of eta_N = alpha sqrt(m* k_N)"));
    t.push_back(number("theta-crit", "theta_crit", "critical_rolling_angle", &ContactOptions::critical_rolling_angle,
                       "critical rolling angle theta_crit, rad"));
    auto beta = number("rolling-damping", "rolling_damping", "rolling_damping", &ContactOptions::rolling_damping,
                       "beta of a rolling dashpot c = beta sqrt(I* k_R/R), a quarter of critical at 0.5 (not in the seed)");
    beta.deposit_default = 0.5;
    beta.deposit_reason = "without it the rolling modes of a deposited bed never come to rest";
    t.push_back(beta);
    t.push_back(number("rolling-stiffness", "rolling_stiffness", "rolling_stiffness", &ContactOptions::rolling_stiffness,
                       "sds: k_roll, N/m", "12 pi gamma = 4 F_C/R", Kind::derived));
    t.push_back(number("rolling-gamma", "rolling_gamma", "rolling_gamma", &ContactOptions::rolling_gamma,
                       "sds: gamma_roll, N s/m", "per pair beta sqrt(I* k_roll)/R, beta = --rolling-damping",
                       Kind::derived));
    t.push_back(number("rolling-friction", "rolling_friction", "rolling_friction", &ContactOptions::rolling_friction,
                       "sds: mu_roll", "2 theta_crit", Kind::derived));
    ContactOptionRow sync{"synchronized-history", "synchronized_history", "synchronized_history", Kind::flag,
                          "springs from full-step velocities", "off"};
    sync.flag = &ContactOptions::synchronized_history;
    t.push_back(sync);
    return t;
}

template <class Entry> std::string keywords(const std::vector<Entry>& registry) {
    std::string s;
    for (const auto& e : registry) s += std::string(s.empty() ? "" : " | ") + e.keyword;
    return s;
}
std::string slot_keywords(const std::string& slot) {
    if (slot == "normal") return keywords(normal_models());
    if (slot == "damping") return keywords(damping_models());
    if (slot == "sliding") return keywords(sliding_models());
    if (slot == "twisting") return keywords(twisting_models());
    return keywords(rolling_models());
}

}  // namespace

const std::vector<ContactOptionRow>& contact_option_table() {
    static const auto table = make_table();
    return table;
}

ContactOptions contact_defaults(ContactTool tool) {
    ContactOptions o;
    if (tool == ContactTool::deposit)
        for (const auto& row : contact_option_table())
            if (row.number && !std::isnan(row.deposit_default)) o.*row.number = row.deposit_default;
    return o;
}

std::string ContactOptionRow::text(const ContactOptions& o) const {
    switch (kind) {
        case Kind::slot: return o.*keyword;
        case Kind::choice: return choice_text(o);
        case Kind::number: return fmt17(o.*number);
        case Kind::derived: return std::isnan(o.*number) ? "auto" : fmt17(o.*number);
        case Kind::flag: return o.*flag ? "true" : "false";
    }
    return "";
}

void ContactOptionRow::parse(ContactOptions& o, const std::string& value) const {
    switch (kind) {
        case Kind::slot: o.*keyword = value; return;
        case Kind::choice: choice_parse(o, value); return;
        case Kind::number:
        case Kind::derived: {
            if (kind == Kind::derived && value == "auto") {
                o.*number = std::numeric_limits<double>::quiet_NaN();
                return;
            }
            char* end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (value.empty() || end != value.c_str() + value.size())
                usage_error(std::string(record_key) + ": '" + value + "' is not a number" +
                            (kind == Kind::derived ? " (or auto)" : ""));
            o.*number = v;
            return;
        }
        case Kind::flag:
            if (value != "true" && value != "false")
                usage_error(std::string(record_key) + ": expected true or false, got '" + value + "'");
            o.*flag = value == "true";
            return;
    }
}

std::string ContactOptionRow::help_text(ContactTool tool) const {
    std::string s = help;
    if (kind == Kind::slot) s += ": " + slot_keywords(option) + (*choices ? std::string("; ") + choices : "");
    if (kind == Kind::choice) s += std::string(": ") + choices;
    const auto value = [&](ContactTool t) {
        if (*default_text) return std::string(default_text);
        const ContactOptions d = contact_defaults(t);
        return kind == Kind::number ? fmt_short(d.*number) : text(d);
    };
    s += " (default " + value(tool);
    if (!std::isnan(deposit_default))
        s += tool == ContactTool::deposit ? std::string("; collide: ") + value(ContactTool::collide) + ", the seed's"
                                          : std::string("; deposit: ") + value(ContactTool::deposit) + ", " + deposit_reason;
    return s + ")";
}

std::string describe(const ContactOptions& o) {
    std::string s;
    for (const auto& row : contact_option_table()) s += (s.empty() ? "" : " ") + std::string(row.describe_key) + "=" + row.text(o);
    return s;
}

}  // namespace sizetopo::dem
