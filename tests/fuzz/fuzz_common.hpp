// Shared by the fuzz targets: the shipped Hubo model, loaded once.
#pragma once

#include <throwkit/robots/loader.hpp>
#include <throwkit/robots/model.hpp>

namespace throwkit::fuzz
{

inline const robots::Model& hubo()
{
    static const robots::Model model = robots::loadModel(robots::defaultRobotPath());
    return model;
}

}  // namespace throwkit::fuzz
