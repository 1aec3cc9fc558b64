# Tests of the e57 format.
