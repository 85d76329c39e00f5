# The observed graph G_O^k.
std_msgs/Header header
uint32 step
grab_tamp/ObjectEvidence[] objects
grab_tamp/Region[] regions
grab_tamp/ObservedRelation[] relations
