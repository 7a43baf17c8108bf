// libFuzzer target: the --joints parser (robots::parseJointAssignments) and the --joints-file JSON object
// (cli::parseJsonText + cli::jointObject + robots::assignJointValues) against the Hubo model. Anything but
// InputError escaping is a bug (libFuzzer reports the uncaught exception).
#include "fuzz_common.hpp"

#include "input_files.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const throwkit::robots::Model& model = throwkit::fuzz::hubo();
    const std::string text(reinterpret_cast<const char*>(data), size);
    Eigen::VectorXd q = model.homeConfiguration();
    try
    {
        throwkit::robots::parseJointAssignments(model, text, q, "--joints");
    }
    catch (const throwkit::InputError&)
    {
    }
    try
    {
        const auto j = throwkit::cli::parseJsonText(text, "--joints-file 'fuzz.json'");
        throwkit::robots::assignJointValues(model, throwkit::cli::jointObject(j, "--joints-file 'fuzz.json'"), q,
                                            "--joints-file 'fuzz.json'");
    }
    catch (const throwkit::InputError&)
    {
    }
    return 0;
}
