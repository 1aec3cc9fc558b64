# Tests of the xyz format.
