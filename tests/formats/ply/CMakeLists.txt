# Tests of the ply format.
