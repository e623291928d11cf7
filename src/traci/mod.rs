//! TraCI: the wire codec, an async connection over TCP, domains and subscriptions.
