#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <cstdio>

int main(int argc, char** argv)
{
    const auto model = throwkit::robots::loadModel(argc > 1 ? argv[1] : throwkit::robots::defaultRobotPath());
    throwkit::robots::Data data(model);
    throwkit::robots::forwardKinematics(model, data, model.homeConfiguration());
    std::printf("%s %d\n", model.name.c_str(), model.nq);
    return model.nq > 0 ? 0 : 1;
}
