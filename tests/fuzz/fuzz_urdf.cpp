// libFuzzer target: the URDF + SRDF loader (robots::loadModelFromStrings). The input is the URDF text, then
// optionally a NUL byte and the SRDF text. A model that loads gets its home pose checked by forward kinematics.
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <cstdint>
#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // An empty input may come as a null pointer: memchr on it is undefined even for size 0.
    const char* text = size > 0 ? reinterpret_cast<const char*>(data) : "";
    const void* nul = size > 0 ? std::memchr(text, '\0', size) : nullptr;
    const std::size_t urdfSize = nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - text) : size;
    const std::string urdf(text, urdfSize);
    const std::string srdf = nul ? std::string(text + urdfSize + 1, size - urdfSize - 1) : std::string();
    try
    {
        throwkit::robots::LoadOptions options;
        options.findSrdfBesideUrdf = false;
        const throwkit::robots::Model model =
            throwkit::robots::loadModelFromStrings(urdf, srdf, "", options, "fuzz.urdf", "fuzz.srdf");
        throwkit::robots::Data d(model);
        throwkit::robots::forwardKinematics(model, d, model.homeConfiguration());
    }
    catch (const throwkit::InputError&)
    {
    }
    return 0;
}
