// libFuzzer target: the walking plan file (cli::parseWalkPlan, `walk --plan`). A short plan that parses is
// turned into a LIPM walking pattern and sampled, as `walk --plan` does (library errors are bad input too).
#include "input_files.hpp"

#include <throwkit/walking/walking.hpp>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    namespace tw = throwkit::walking;
    try
    {
        const tw::FootstepPlan plan =
            throwkit::cli::parseWalkPlan(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", 0.19);
        if (plan.steps.size() <= 6)
        {
            tw::LipmWalkOptions options;
            options.footholds = tw::FootholdMode::Plan;
            const tw::WalkingPattern pattern = tw::LipmWalkGenerator(options).generate(plan);
            pattern.sample(50.0);
        }
    }
    catch (const throwkit::InputError&)
    {
    }
    catch (const tw::WalkingInputError&)
    {
    }
    return 0;
}
