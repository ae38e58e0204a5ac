// aeroform: the command-line program, the one place where engine and render meet.
#include "render/cli/main.h"

int main(int argc, char** argv) { return aeroform::cli::Main(argc, argv); }
