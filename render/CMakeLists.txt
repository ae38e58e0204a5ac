# render/: snapshots to pixels, and the aeroform program (the one place engine and render meet)
add_subdirectory(cli)
