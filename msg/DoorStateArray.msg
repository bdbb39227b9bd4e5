# All doors of the simulated world, in world order. Latched; republished on
# every change. header.stamp: sim time of the change.
Header header
DoorState[] doors
