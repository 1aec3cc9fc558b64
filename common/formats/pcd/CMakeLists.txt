# Owned by the pcd format.
