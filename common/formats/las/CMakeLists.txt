# Owned by the las format.
