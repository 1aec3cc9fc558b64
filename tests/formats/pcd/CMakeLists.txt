# Tests of the pcd format.
