# The state of one door of the simulated world.
string OPENING_HUMAN=human         # a person opens it after the robot waited in front
string OPENING_AUTOMATIC=automatic # opens while the robot is in front of it
string OPENING_OPEN=open           # a doorway without a leaf (always open)
string name
string opening                # human | automatic | open
bool open
string override_mode          # none | force_open | force_closed
float64 waited                # [s] the robot has been waiting in front (human doors)
