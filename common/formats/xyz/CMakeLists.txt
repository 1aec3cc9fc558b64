# Owned by the xyz format.
