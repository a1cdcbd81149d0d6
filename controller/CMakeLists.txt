# The controller library lands with its issue; nothing to build yet.
