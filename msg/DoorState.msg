# The state of one door of the simulated world.
# Values of `opening` (no comments after string constants: they would be part of the value):
# human: a person opens it after the robot waited in front of it;
# automatic: it opens while the robot is in front of it;
# open: a doorway without a leaf (always open).
string OPENING_HUMAN=human
string OPENING_AUTOMATIC=automatic
string OPENING_OPEN=open
string name
string opening                # human | automatic | open
bool open
string override_mode          # none | force_open | force_closed
float64 waited                # [s] the robot has been waiting in front (human doors)
