// libFuzzer target: the collision case file (cli::parseCollisionCaseFile), then every case's joints applied to
// the Hubo model as `collision regress` does.
#include "fuzz_common.hpp"

#include "input_files.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const throwkit::robots::Model& model = throwkit::fuzz::hubo();
    try
    {
        const auto file =
            throwkit::cli::parseCollisionCaseFile(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
        for (const auto& c : file.cases)
        {
            Eigen::VectorXd q = model.homeConfiguration();
            throwkit::robots::assignJointValues(model, c.joints, q, c.where);
        }
    }
    catch (const throwkit::InputError&)
    {
    }
    return 0;
}
