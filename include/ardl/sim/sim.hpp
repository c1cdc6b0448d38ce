// Umbrella header of ardl::sim (MuJoCo simulation and tracking experiments; link ardl::sim).
#pragma once

#include "ardl/sim/experiment.hpp"
#include "ardl/sim/mjcf.hpp"
#include "ardl/sim/mujoco_parity.hpp"
#include "ardl/sim/simulation.hpp"
#include "ardl/sim/summary.hpp"
#include "ardl/sim/trajectory.hpp"
