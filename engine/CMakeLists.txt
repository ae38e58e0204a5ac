# engine/: the simulation; never includes render/
add_subdirectory(core)
add_subdirectory(atmosphere)
add_subdirectory(avoidance)
add_subdirectory(formation)
add_subdirectory(perturbed)
add_subdirectory(scene)
add_subdirectory(output)
add_subdirectory(study)
