# Owned by the e57 format.
