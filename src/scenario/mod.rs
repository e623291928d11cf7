//! Route files, route generation and traffic demand.
