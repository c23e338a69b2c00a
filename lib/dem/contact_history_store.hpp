// Per-contact histories keyed by particle pair (or particle–wall), surviving neighbour rebuilds.
#pragma once
#include <cstdint>
#include <unordered_map>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// Histories keyed by particle identity, not by neighbour-list slot, so a JKR neck or a loaded
/// spring survives neighbour-list rebuilds and periodic wraps (LAMMPS PR #4060, #4685 lost them).
/// The history of a pair is stored for the ordered pair (i < j), i.e. as "i relative to j";
/// evaluate the pair in that order. References stay valid while other entries are inserted or
/// erased (node-based map), so a serial neighbour-list build can insert and keep pointers that
/// threads then update, each contact by one thread only.
class ContactHistoryStore {
public:
    /// Key of the pair i < j of particle ids (32 bits each).
    static std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) {
        return (static_cast<std::uint64_t>(i) << 32) | j;
    }
    /// Key of particle i with wall w (wall ids live above every particle id).
    static std::uint64_t wall_key(std::uint32_t i, std::uint32_t wall) {
        return (static_cast<std::uint64_t>(i) << 32) | (0xFFFFFFFFu - wall);
    }

    /// The history of `key`, created empty (not touching) if absent.
    ContactHistory& at(std::uint64_t key) { return map_[key]; }
    /// The history of `key`, or nullptr.
    ContactHistory* find(std::uint64_t key) {
        auto it = map_.find(key);
        return it == map_.end() ? nullptr : &it->second;
    }
    /// Drops histories whose contact is not touching (they carry no state); returns how many.
    std::size_t erase_untouched() { return std::erase_if(map_, [](const auto& kv) { return !kv.second.touching; }); }
    std::size_t size() const { return map_.size(); }

private:
    std::unordered_map<std::uint64_t, ContactHistory> map_;
};

}  // namespace sizetopo::dem
