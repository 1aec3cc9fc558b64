# Tests of the ptx format.
