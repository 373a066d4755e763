// Health checks of the channel system, the same for PD and SPH: the driver calls the
// method's check_health() after every advance(); a broken state throws suspension::Error
// naming the step, the particle or disc and the cause. `at` starts every message, e.g.
// "PD blow-up at step 1200" or "SPH blow-up at equilibration step 400".
#pragma once

#include <suspension/engine/channel_system.hpp>

#include <functional>
#include <string>

namespace suspension::engine {

// Every mobile fluid particle: a finite position and velocity (and whatever `finite_too`
// says, e.g. SPH's density; `state` names what was checked, "position or velocity"),
// slower than 5 v_s, inside the walls (within a of the outer rows). `more(i, who)` runs
// between the speed and the wall check for method-specific limits (`who` = at + ": fluid
// particle <tag>").
void check_fluid(const ChannelSystem& system, const std::string& at, const std::string& state,
                 const std::function<bool(std::size_t)>& finite_too = {},
                 const std::function<void(std::size_t, const std::string&)>& more = {});

// Every disc: a finite state, its centre out of the walls, no two member rings overlapping.
void check_discs(const ChannelSystem& system, const std::string& at);

}  // namespace suspension::engine
