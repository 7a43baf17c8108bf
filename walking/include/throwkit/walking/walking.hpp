// throwkit::walking -- everything of the walking module (LIPM core, foot placement, footsteps, generators).
#pragma once

#include <throwkit/walking/errors.hpp>
#include <throwkit/walking/foot_placement.hpp>
#include <throwkit/walking/footstep.hpp>
#include <throwkit/walking/fourier.hpp>
#include <throwkit/walking/lipm.hpp>
#include <throwkit/walking/lipm_walk.hpp>
#include <throwkit/walking/pattern.hpp>
#include <throwkit/walking/reference.hpp>
#include <throwkit/walking/support_polygon.hpp>
