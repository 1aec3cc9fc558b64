#ifndef SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_RPC_H_
#define SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_RPC_H_

#include <memory>

#include "common/rpc/auth.h"
#include "common/store/store.h"
#include "scanforge/v1/collision.grpc.pb.h"

namespace scanforge {

// CollisionService (scanforge/v1/collision.proto) on the surveys of `store`: the survey's f_g
// from its newest ground job (FAILED_PRECONDITION naming the survey when it has none), corridors
// from ProcessCorridorCache(). Viewers may call it. Deadlines and cancellation are checked
// between chunks of poses.
std::unique_ptr<grpc::Service> MakeCollisionRpcService(Store* store, const Authorizer* auth);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_RPC_H_
