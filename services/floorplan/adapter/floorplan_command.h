#ifndef SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_COMMAND_H_
#define SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_COMMAND_H_

namespace scanforge {

// `scanforge floorplan (FILE... | --survey=ID) --out=DIR [flags]`, offline on the data directory.
int RunFloorplanCommand(int argc, char** argv);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_COMMAND_H_
