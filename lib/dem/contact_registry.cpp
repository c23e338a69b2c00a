// The sub-model registry: one line per sub-model. To add one, write its class in the slot's
// header (contact_<slot>.hpp) and add a line here; nothing else changes.
#include "dem/contact_damping.hpp"
#include "dem/contact_model.hpp"
#include "dem/contact_normal.hpp"
#include "dem/contact_rolling.hpp"
#include "dem/contact_sliding.hpp"
#include "dem/contact_twisting.hpp"

namespace sizetopo::dem {

namespace {
template <class M> NormalEntry normal() { return {M::keyword, M::cohesive, &M::evaluate}; }
template <class M> DampingEntry damping() { return {M::keyword, &M::coefficient}; }
template <class M> SlidingEntry sliding() { return {M::keyword, M::has_stiffness, &M::evaluate}; }
template <class M> TwistingEntry twisting() { return {M::keyword, M::needs_sliding_stiffness, &M::evaluate}; }
template <class M> RollingEntry rolling() { return {M::keyword, M::needs_cohesion, &M::evaluate}; }
}  // namespace

const std::vector<NormalEntry>& normal_models() {
    static const std::vector<NormalEntry> registry{
        normal<NormalHertz>(),
        normal<NormalJKR>(),
    };
    return registry;
}
const std::vector<DampingEntry>& damping_models() {
    static const std::vector<DampingEntry> registry{
        damping<DampingMarshall>(),
        damping<DampingNone>(),
    };
    return registry;
}
const std::vector<SlidingEntry>& sliding_models() {
    static const std::vector<SlidingEntry> registry{
        sliding<SlidingMindlin>(),
        sliding<SlidingNone>(),
    };
    return registry;
}
const std::vector<TwistingEntry>& twisting_models() {
    static const std::vector<TwistingEntry> registry{
        twisting<TwistingMarshall>(),
        twisting<TwistingNone>(),
    };
    return registry;
}
const std::vector<RollingEntry>& rolling_models() {
    static const std::vector<RollingEntry> registry{
        rolling<RollingMarshall>(),
        rolling<RollingNone>(),
    };
    return registry;
}

}  // namespace sizetopo::dem
