//! Route files, the route planner and route generation, on the shipped towns and on
//! nets nobody here made.
