# Owned by the ptx format.
