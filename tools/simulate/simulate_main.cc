// scanforge-simulate: the survey simulator on its own, until `scanforge simulate` is wired in.
#include "tools/simulate/simulate_command.h"

int main(int argc, char** argv) { return scanforge::simulate::RunSimulateCommand(argc, argv); }
