# Tests of the las format.
