/// @file igmp.hpp
/// Umbrella header of the core library (Eigen only). The FCL checker is included explicitly from
/// `igmp/collision/fcl/`.
#pragma once

#include "igmp/core/concepts.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/core/status.hpp"
#include "igmp/core/stop_condition.hpp"
#include "igmp/core/timer.hpp"
#include "igmp/core/types.hpp"
