// Each skill's configuration, taken from the explorer's one (explorer_config.h): the
// explorer's parameters are declared once, with their units and reasons, and every skill
// reads the share it needs from them here. Allocation-free.
#pragma once

#include "firmware/core/explore/back_off.h"
#include "firmware/core/explore/escape.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/explore/follow.h"
#include "firmware/core/explore/lean.h"
#include "firmware/core/explore/plane_sweep.h"
#include "firmware/core/explore/press.h"
#include "firmware/core/explore/top_probe.h"
#include "firmware/core/explore/transit.h"

namespace tactus::explore {

EscapeConfig EscapeConfigOf(const ExplorerConfig& c);
BackOffConfig BackOffConfigOf(const ExplorerConfig& c);
TransitConfig TransitConfigOf(const ExplorerConfig& c);
PressConfig PressConfigOf(const ExplorerConfig& c);
FollowConfig FollowConfigOf(const ExplorerConfig& c);
TopProbeConfig TopProbeConfigOf(const ExplorerConfig& c);
SweepConfig SweepConfigOf(const ExplorerConfig& c);
LeanConfig LeanConfigOf(const ExplorerConfig& c);

}  // namespace tactus::explore
