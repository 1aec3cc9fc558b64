# Owned by the ply format.
