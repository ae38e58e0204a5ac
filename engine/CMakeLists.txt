# engine/: the simulation; never includes render/
add_subdirectory(io)
add_subdirectory(core)
add_subdirectory(atmosphere)
# before the controller families, which add their compile steps to it
add_subdirectory(scene)
add_subdirectory(avoidance)
add_subdirectory(formation)
add_subdirectory(perturbed)
add_subdirectory(thrust)
add_subdirectory(external)
add_subdirectory(output)
add_subdirectory(study)
