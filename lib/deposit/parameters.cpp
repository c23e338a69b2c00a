// Parameters: Ad/r_p0/U0 resolution, validation, and the /parameters record (and its inverse).
#include "deposit/parameters.hpp"

#include <cmath>

#include "core/error.hpp"
#include "dem/contact_options.hpp"
#include "io/parameter_set.hpp"
#include "io/provenance.hpp"
#include "io/size_table.hpp"

namespace sizetopo::deposit {

namespace {
std::string num(double v) { return io::format_double(v); }
void require(bool ok, const std::string& message) {
    if (!ok) usage_error(message);
}
}  // namespace

const char* to_string(SettlingGate g) { return g == SettlingGate::fill ? "fill" : "network"; }

SettlingGate parse_settling_gate(const std::string& word, const std::string& where) {
    if (word == "fill") return SettlingGate::fill;
    if (word == "network") return SettlingGate::network;
    usage_error(where + " must be network or fill, got '" + word + "'");
}

void Parameters::resolve_adhesion(bool ad_given, bool r0_given, bool u0_given) {
    const double gamma = material.surface_energy, rho = material.density;
    if (!ad_given) {
        ad = adhesion_number(gamma, rho, u0, r0);
        return;
    }
    require(std::isfinite(ad) && ad > 0, "--ad must be > 0, got " + num(ad));
    require(gamma > 0, "--ad needs a surface energy --gamma > 0");
    if (r0_given && u0_given) {
        const double implied = adhesion_number(gamma, rho, u0, r0);
        if (std::abs(implied - ad) > 1e-6 * ad)
            usage_error("inconsistent --ad " + num(ad) + ", --r0 " + num(r0) + " m and --u0 " + num(u0) +
                        " m/s: γ/(ρ U0² r_p0) = " + num(implied) + "; give --ad with only one of --r0 and --u0");
    } else if (u0_given) {
        r0 = gamma / (rho * u0 * u0 * ad);  // r_p0 = γ/(ρ U0² Ad)
    } else {
        u0 = std::sqrt(gamma / (rho * r0 * ad));  // U0 = √(γ/(ρ r_p0 Ad)); r_p0 given or defaulted
    }
}

void Parameters::resolve_continuation(const std::vector<double>& radii, bool r0_given, bool ad_given, bool u0_given,
                                      bool settling_given) {
    if (!r0_given && !radii.empty()) {
        double mean = 0;
        for (double r : radii) mean += r;
        r0 = mean / double(radii.size());
    }
    resolve_adhesion(ad_given, true, u0_given);
    if (!settling_given) settling_damping = 0;
}

bool Parameters::take_table_r0(bool r0_given) {
    if (sizes.kind != SizeKind::table) return r0_given;
    if (r0_given && std::abs(r0 - sizes.table_r0) > 1e-6 * sizes.table_r0)
        usage_error("--r0 " + num(r0) + " m differs from the size table's number-mean radius " + num(sizes.table_r0) +
                    " m (" + sizes.table_source + "); leave --r0 out");
    r0 = sizes.table_r0;
    return true;
}

void Parameters::validate() const {
    require(n > 0, "--n must be > 0, got " + std::to_string(n));
    require(n < (std::int64_t(1) << 31), "--n must be < 2^31, got " + std::to_string(n));
    sizes.validate();
    require(std::isfinite(r0) && r0 > 0, "--r0 must be > 0 m, got " + num(r0));
    require(std::isfinite(u0) && u0 > 0, "--u0 must be > 0 m/s, got " + num(u0));
    require(std::isfinite(material.youngs_modulus) && material.youngs_modulus > 0, "--E must be > 0 Pa, got " + num(material.youngs_modulus));
    require(material.poisson_ratio > -1 && material.poisson_ratio < 0.5, "--nu must lie in (-1, 0.5), got " + num(material.poisson_ratio));
    require(std::isfinite(material.surface_energy) && material.surface_energy >= 0, "--gamma must be >= 0 J/m^2, got " + num(material.surface_energy));
    require(std::isfinite(material.density) && material.density > 0, "--rho must be > 0 kg/m^3, got " + num(material.density));
    require(std::isfinite(contact.rolling_damping) && contact.rolling_damping >= 0, "--rolling-damping must be >= 0, got " + num(contact.rolling_damping));
    auto unset_or = [](double v, bool ok) { return std::isnan(v) || (std::isfinite(v) && ok); };
    require(unset_or(contact.rolling_stiffness, contact.rolling_stiffness > 0), "--rolling-stiffness must be > 0 N/m, got " + num(contact.rolling_stiffness));
    require(unset_or(contact.rolling_gamma, contact.rolling_gamma >= 0), "--rolling-gamma must be >= 0 N s/m, got " + num(contact.rolling_gamma));
    require(unset_or(contact.rolling_friction, contact.rolling_friction >= 0), "--rolling-friction must be >= 0, got " + num(contact.rolling_friction));
    require(wall_modulus > 0, "--wall-E must be > 0 Pa (inf: rigid), got " + num(wall_modulus));
    require(std::isfinite(footprint) && footprint > 0, "--footprint must be > 0 (units of r_p0), got " + num(footprint));
    require(std::isfinite(gravity) && gravity >= 0, "--gravity must be >= 0 m/s^2, got " + num(gravity));
    require(std::isfinite(dt) && dt >= 0, "--dt must be > 0 s (or 0 for the default), got " + num(dt));
    require(std::isfinite(skin) && skin > 0, "--skin must be > 0 (units of r_p0), got " + num(skin));
    require(std::isfinite(insertion_gap) && insertion_gap >= 0, "--insertion-gap must be >= 0 (units of r_p0), got " + num(insertion_gap));
    require(lid_gap >= 2, "--lid must be >= 2 (units of r_p0 above the insertion plane) or inf, got " + num(lid_gap));
    require(std::isfinite(feed_fraction) && feed_fraction > 0 && feed_fraction < 0.5, "--feed-fraction must lie in (0, 0.5), got " + num(feed_fraction));
    require(std::isfinite(feed_rate) && feed_rate >= 0, "--feed-rate must be >= 0 per s, got " + num(feed_rate));
    require(!feed_one_at_a_time || sleeping, "--feed-one-at-a-time needs --sleeping on (it waits for the bed to fall asleep)");
    require(check_every > 0, "--check-every must be > 0 steps");
    require(observable_samples == 0 || observable_samples >= 3, "--observable-samples must be 0 (all) or >= 3");
    require(rest_checks > 0, "--rest-checks must be > 0");
    require(rest_kinetic > 0 && rest_speed > 0, "rest thresholds must be > 0");
    require(settling_damping >= 0 && settling_damping < 1, "--settling-damping must lie in [0, 1), got " + num(settling_damping));
    require(sleep_hops >= 1, "--sleep-hops must be >= 1, got " + std::to_string(sleep_hops));
    require(sleep_speed > 0, "--sleep-speed must be > 0 (in U0), got " + num(sleep_speed));
    require(fill_damping >= 0 && fill_damping < 1, "--fill-damping must lie in [0, 1), got " + num(fill_damping));
    require(wake_speed > sleep_speed, "--wake-speed must exceed --sleep-speed (both in U0), got " + num(wake_speed));
    require(wake_force > 0, "--wake-force must be > 0 (a fraction of a sleeper's force capacity), got " + num(wake_force));
    require(max_time > 0 && max_wall > 0 && max_steps > 0, "time and step limits must be > 0");
    require(bulk_margin >= 0, "--bulk-margin must be >= 0");
    dem::ContactModel::validate(contact);
    if (floor) dem::ContactModel::validate(floor_contact());
}

void Parameters::record(io::ParameterSet& out) const {
    out.set("n", double(n));
    out.set("distribution", to_string(sizes.kind));
    out.set("sigma", sizes.sigma);
    out.set("r_min_over_r0", sizes.r_min);
    out.set("r_max_over_r0", sizes.r_max);
    io::record_size_extras(sizes, out);
    out.set("r0", r0);
    out.set("u0", u0);
    out.set("ad", ad);
    out.set("E", material.youngs_modulus);
    out.set("nu", material.poisson_ratio);
    out.set("gamma", material.surface_energy);
    out.set("rho", material.density);
    out.set("wall_E", wall_modulus);
    out.set("floor", floor ? "adhesive-wall" : "none");
    out.set("floor_normal", floor_normal.empty() ? contact.normal : floor_normal);
    // The contact options, one attribute per row of dem::contact_option_table(); `rolling sds`
    // coefficients in SI, "auto": derived (dem::ContactOptions).
    for (const auto& row : dem::contact_option_table()) {
        if (row.kind == dem::ContactOptionRow::Kind::number ||
            (row.kind == dem::ContactOptionRow::Kind::derived && !std::isnan(contact.*row.number)))
            out.set(row.record_key, contact.*row.number);
        else
            out.set(row.record_key, row.text(contact));
    }
    out.set("footprint_over_r0", footprint);
    out.set("gravity", gravity);
    out.set("dt", dt);
    out.set("force_dt", force_dt ? "true" : "false");
    out.set("skin_over_r0", skin);
    out.set("insertion_gap_over_r0", insertion_gap);
    out.set("lid_gap_over_r0", lid_gap);
    out.set("feed_fraction", feed_fraction);
    out.set("feed_rate", feed_rate);
    out.set("feed_one_at_a_time", feed_one_at_a_time ? "true" : "false");
    out.set("check_every", double(check_every));
    out.set("observable_samples", double(observable_samples));
    out.set("rest_checks", double(rest_checks));
    out.set("rest_kinetic", rest_kinetic);
    out.set("rest_speed", rest_speed);
    out.set("settling_damping", settling_damping);
    out.set("settling_gate", to_string(settling_gate));
    out.set("sleeping", sleeping ? "true" : "false");
    out.set("sleep_speed_over_u0", sleep_speed);
    out.set("fill_damping", fill_damping);
    out.set("sleep_hops", double(sleep_hops));
    out.set("wake_speed_over_u0", wake_speed);
    out.set("wake_force", wake_force);
    out.set("max_time", max_time);
    out.set("max_wall", max_wall);
    out.set("max_steps", double(max_steps));
    out.set("seed", std::to_string(seed));
    out.set("bulk_margin_over_r0", bulk_margin);
}

Parameters Parameters::from_record(const io::ParameterSet& in, const std::string& where) {
    Parameters p;
    auto number = [&](const char* name, double fallback) -> double {
        if (auto v = in.number(name)) return *v;
        if (in.text(name)) data_error(where + ": /parameters", "attribute '" + std::string(name) + "' is not a number");
        return fallback;
    };
    auto text = [&](const char* name, const std::string& fallback) -> std::string {
        if (auto v = in.text(name)) return *v;
        return fallback;
    };
    p.n = std::int64_t(number("n", double(p.n)));
    p.sizes.kind = parse_size_kind(text("distribution", to_string(p.sizes.kind)));
    p.sizes.sigma = number("sigma", p.sizes.sigma);
    p.sizes.r_min = number("r_min_over_r0", p.sizes.r_min);
    p.sizes.r_max = number("r_max_over_r0", p.sizes.r_max);
    io::read_size_extras(in, p.sizes, where);
    p.r0 = number("r0", p.r0);
    p.u0 = number("u0", p.u0);
    p.ad = number("ad", p.ad);
    p.material.youngs_modulus = number("E", p.material.youngs_modulus);
    p.material.poisson_ratio = number("nu", p.material.poisson_ratio);
    p.material.surface_energy = number("gamma", p.material.surface_energy);
    p.material.density = number("rho", p.material.density);
    p.wall_modulus = number("wall_E", p.wall_modulus);
    p.floor = text("floor", "adhesive-wall") != "none";
    using Kind = dem::ContactOptionRow::Kind;
    for (const auto& row : dem::contact_option_table()) {
        auto& c = p.contact;
        if (row.kind == Kind::number) {
            c.*row.number = number(row.record_key, c.*row.number);
        } else if (row.kind == Kind::derived) {
            const auto v = in.text(row.record_key);
            c.*row.number = v && *v == "auto" ? std::numeric_limits<double>::quiet_NaN() : number(row.record_key, c.*row.number);
        } else if (const auto v = in.text(row.record_key)) {
            try {
                row.parse(c, *v);
            } catch (const Error& e) {
                data_error(where + ": /parameters", std::string("attribute '") + row.record_key + "': " + e.what());
            }
        }
    }
    p.floor_normal = text("floor_normal", "");
    if (p.floor_normal == p.contact.normal) p.floor_normal.clear();
    p.footprint = number("footprint_over_r0", p.footprint);
    p.gravity = number("gravity", p.gravity);
    p.dt = number("dt", p.dt);
    p.force_dt = text("force_dt", "false") == "true";
    p.skin = number("skin_over_r0", p.skin);
    p.insertion_gap = number("insertion_gap_over_r0", p.insertion_gap);
    p.lid_gap = number("lid_gap_over_r0", p.lid_gap);
    p.feed_fraction = number("feed_fraction", p.feed_fraction);
    p.feed_rate = number("feed_rate", p.feed_rate);
    p.feed_one_at_a_time = text("feed_one_at_a_time", "false") == "true";
    p.check_every = int(number("check_every", p.check_every));
    // Records older than the option kept every sample; thinning changes no trajectory, so they
    // are resumed with the default and write the same packing as a run started now.
    p.observable_samples = int(number("observable_samples", p.observable_samples));
    p.rest_checks = int(number("rest_checks", p.rest_checks));
    p.rest_kinetic = number("rest_kinetic", p.rest_kinetic);
    p.rest_speed = number("rest_speed", p.rest_speed);
    p.settling_damping = number("settling_damping", 0.0);  // records older than the option had none
    // Records older than the option had the network gate.
    p.settling_gate = parse_settling_gate(text("settling_gate", "network"), where + ": /parameters/settling_gate");
    p.sleeping = text("sleeping", "false") == "true";  // records older than the option did not sleep
    p.sleep_speed = number("sleep_speed_over_u0", p.rest_speed);  // records older than the option slept below the rest speed
    p.fill_damping = number("fill_damping", 0.0);  // records older than the option had none
    p.sleep_hops = int(number("sleep_hops", p.sleep_hops));
    p.wake_speed = number("wake_speed_over_u0", p.wake_speed);
    // Records older than the option woke on contacts and speed only.
    p.wake_force = number("wake_force", std::numeric_limits<double>::infinity());
    p.max_time = number("max_time", p.max_time);
    p.max_wall = number("max_wall", p.max_wall);
    p.max_steps = std::int64_t(number("max_steps", double(p.max_steps)));
    p.seed = std::stoull(text("seed", "1"));
    p.bulk_margin = number("bulk_margin_over_r0", p.bulk_margin);
    return p;
}

}  // namespace sizetopo::deposit
