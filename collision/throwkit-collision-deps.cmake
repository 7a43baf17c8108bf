# Dependencies of throwkit::collision, included by throwkit-config.cmake when present.
include(CMakeFindDependencyMacro)
find_dependency(fcl)
find_dependency(assimp)
