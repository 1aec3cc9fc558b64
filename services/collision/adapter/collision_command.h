#ifndef SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_COMMAND_H_
#define SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_COMMAND_H_

namespace scanforge {

// `scanforge collision (--survey=ID | --input=FILES) --vehicle=vehicle.json --path=path.json
// --out=DIR`: the collision job offline, on the data directory.
int RunCollisionCommand(int argc, char** argv);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_COMMAND_H_
