// throwkit CLI -- every command group registers its subcommands here.
#pragma once

#include <CLI/CLI.hpp>

namespace throwkit::cli
{

/// `robot info`, `fk`, `jacobian`
void registerRobotCommands(CLI::App& app);
/// `walk`
void registerWalkCommand(CLI::App& app);
/// `collide`, `collision acm`, `collision regress`
void registerCollisionCommands(CLI::App& app);
/// `srm build|info|query|merge|export`
void registerSrmCommands(CLI::App& app);
/// `throw plan`
void registerThrowCommands(CLI::App& app);
/// `throw max-speed` (added under the `throw` command by registerThrowCommands).
void registerMaxSpeedCommand(CLI::App* throwCommand);
/// `throw keyframe` (after registerThrowCommands: it joins the `throw` group)
void registerKeyframeCommand(CLI::App& app);

}  // namespace throwkit::cli
