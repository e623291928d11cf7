//! TraCI command and variable identifiers.
//!
//! Source: the TraCI constants of SUMO 1.28 (`TraCIConstants.h`, mirrored by the
//! `traci` 1.28.0 Python package's `constants.py`), TRACI_VERSION 22. Only the ids
//! tat-sumo uses are listed; names follow SUMO's so they can be looked up there.
//! Variable ids are reused across domains (0x40 is a vehicle's and a person's speed):
//! always pair a variable with its domain's command id.

/// The TraCI API level this client speaks.
pub const TRACI_VERSION: i32 = 22;

// --- control commands -------------------------------------------------------------
pub const CMD_GETVERSION: u8 = 0x00;
pub const CMD_LOAD: u8 = 0x01;
pub const CMD_SIMSTEP: u8 = 0x02;
pub const CMD_SETORDER: u8 = 0x03;
pub const CMD_EXECUTEMOVE: u8 = 0x7D;
pub const CMD_ADD_SUBSCRIPTION_FILTER: u8 = 0x7E;
pub const CMD_CLOSE: u8 = 0x7F;

// --- status results ---------------------------------------------------------------
pub const RTYPE_OK: u8 = 0x00;
pub const RTYPE_NOTIMPLEMENTED: u8 = 0x01;
pub const RTYPE_ERR: u8 = 0xFF;

// --- domain command ids: get / set / subscribe variable / subscribe context ----------
// (responses are +0x10 of the request id)
pub const CMD_GET_TL_VARIABLE: u8 = 0xa2;
pub const CMD_SET_TL_VARIABLE: u8 = 0xc2;
pub const CMD_SUBSCRIBE_TL_VARIABLE: u8 = 0xd2;
pub const CMD_SUBSCRIBE_TL_CONTEXT: u8 = 0x82;
pub const CMD_GET_LANE_VARIABLE: u8 = 0xa3;
pub const CMD_SET_LANE_VARIABLE: u8 = 0xc3;
pub const CMD_SUBSCRIBE_LANE_VARIABLE: u8 = 0xd3;
pub const CMD_SUBSCRIBE_LANE_CONTEXT: u8 = 0x83;
pub const CMD_GET_VEHICLE_VARIABLE: u8 = 0xa4;
pub const CMD_SET_VEHICLE_VARIABLE: u8 = 0xc4;
pub const CMD_SUBSCRIBE_VEHICLE_VARIABLE: u8 = 0xd4;
pub const CMD_SUBSCRIBE_VEHICLE_CONTEXT: u8 = 0x84;
pub const CMD_GET_VEHICLETYPE_VARIABLE: u8 = 0xa5;
pub const CMD_SET_VEHICLETYPE_VARIABLE: u8 = 0xc5;
pub const CMD_SUBSCRIBE_VEHICLETYPE_VARIABLE: u8 = 0xd5;
pub const CMD_SUBSCRIBE_VEHICLETYPE_CONTEXT: u8 = 0x85;
pub const CMD_GET_ROUTE_VARIABLE: u8 = 0xa6;
pub const CMD_SET_ROUTE_VARIABLE: u8 = 0xc6;
pub const CMD_SUBSCRIBE_ROUTE_VARIABLE: u8 = 0xd6;
pub const CMD_SUBSCRIBE_ROUTE_CONTEXT: u8 = 0x86;
pub const CMD_GET_JUNCTION_VARIABLE: u8 = 0xa9;
pub const CMD_SET_JUNCTION_VARIABLE: u8 = 0xc9;
pub const CMD_SUBSCRIBE_JUNCTION_VARIABLE: u8 = 0xd9;
pub const CMD_SUBSCRIBE_JUNCTION_CONTEXT: u8 = 0x89;
pub const CMD_GET_EDGE_VARIABLE: u8 = 0xaa;
pub const CMD_SET_EDGE_VARIABLE: u8 = 0xca;
pub const CMD_SUBSCRIBE_EDGE_VARIABLE: u8 = 0xda;
pub const CMD_SUBSCRIBE_EDGE_CONTEXT: u8 = 0x8a;
pub const CMD_GET_SIM_VARIABLE: u8 = 0xab;
pub const CMD_SET_SIM_VARIABLE: u8 = 0xcb;
pub const CMD_SUBSCRIBE_SIM_VARIABLE: u8 = 0xdb;
pub const CMD_SUBSCRIBE_SIM_CONTEXT: u8 = 0x8b;
pub const CMD_GET_PERSON_VARIABLE: u8 = 0xae;
pub const CMD_SET_PERSON_VARIABLE: u8 = 0xce;
pub const CMD_SUBSCRIBE_PERSON_VARIABLE: u8 = 0xde;
pub const CMD_SUBSCRIBE_PERSON_CONTEXT: u8 = 0x8e;

// --- subscription filters (CMD_ADD_SUBSCRIPTION_FILTER) -------------------------------
pub const FILTER_TYPE_NONE: u8 = 0x00;
pub const FILTER_TYPE_LANES: u8 = 0x01;
pub const FILTER_TYPE_NOOPPOSITE: u8 = 0x02;
pub const FILTER_TYPE_DOWNSTREAM_DIST: u8 = 0x03;
pub const FILTER_TYPE_UPSTREAM_DIST: u8 = 0x04;
pub const FILTER_TYPE_LEAD_FOLLOW: u8 = 0x05;
pub const FILTER_TYPE_TURN: u8 = 0x07;
pub const FILTER_TYPE_VCLASS: u8 = 0x08;
pub const FILTER_TYPE_VTYPE: u8 = 0x09;
pub const FILTER_TYPE_FIELD_OF_VISION: u8 = 0x0A;
pub const FILTER_TYPE_LATERAL_DIST: u8 = 0x0B;

// --- special values -----------------------------------------------------------------
pub const INVALID_DOUBLE_VALUE: f64 = -1073741824.0;
pub const INVALID_INT_VALUE: i32 = -1073741824;
pub const MAX_ORDER: i32 = 1073741824;

// --- common variables ---------------------------------------------------------------
pub const ID_LIST: u8 = 0x00;
pub const ID_COUNT: u8 = 0x01;
pub const VAR_PARAMETER: u8 = 0x7e;

// --- vehicle / person / type variables (shared ids) -----------------------------------
pub const LAST_STEP_VEHICLE_NUMBER: u8 = 0x10;
pub const LAST_STEP_MEAN_SPEED: u8 = 0x11;
pub const LAST_STEP_VEHICLE_ID_LIST: u8 = 0x12;
pub const LAST_STEP_PERSON_ID_LIST: u8 = 0x1a;
pub const VAR_SPEED_LAT: u8 = 0x32;
pub const VAR_SLOPE: u8 = 0x36;
pub const VAR_POSITION3D: u8 = 0x39;
pub const VAR_SPEED: u8 = 0x40;
pub const VAR_MAXSPEED: u8 = 0x41;
pub const VAR_POSITION: u8 = 0x42;
pub const VAR_ANGLE: u8 = 0x43;
pub const VAR_LENGTH: u8 = 0x44;
pub const VAR_COLOR: u8 = 0x45;
pub const VAR_ACCEL: u8 = 0x46;
pub const VAR_DECEL: u8 = 0x47;
pub const VAR_VEHICLECLASS: u8 = 0x49;
pub const VAR_MINGAP: u8 = 0x4c;
pub const VAR_WIDTH: u8 = 0x4d;
pub const VAR_SHAPE: u8 = 0x4e;
pub const VAR_TYPE: u8 = 0x4f;
pub const VAR_ROAD_ID: u8 = 0x50;
pub const VAR_LANE_ID: u8 = 0x51;
pub const VAR_LANE_INDEX: u8 = 0x52;
pub const VAR_ROUTE_ID: u8 = 0x53;
pub const VAR_EDGES: u8 = 0x54;
pub const VAR_LANEPOSITION: u8 = 0x56;
pub const VAR_ROUTE: u8 = 0x57;
pub const VAR_SIGNALS: u8 = 0x5b;
pub const VAR_MOVE_TO: u8 = 0x5c;
pub const VAR_LEADER: u8 = 0x68;
pub const VAR_NEXT_TLS: u8 = 0x70;
pub const VAR_ACCELERATION: u8 = 0x72;
pub const VAR_WAITING_TIME: u8 = 0x7a;
pub const VAR_SPEEDSETMODE: u8 = 0xb3;
pub const MOVE_TO_XY: u8 = 0xb4;
pub const VAR_LANECHANGE_MODE: u8 = 0xb6;
pub const VAR_LANEPOSITION_LAT: u8 = 0xb8;
pub const VAR_HEIGHT: u8 = 0xbc;
pub const VAR_STAGE: u8 = 0xc0;
pub const VAR_NEXT_EDGE: u8 = 0xc1;
pub const VAR_VEHICLE: u8 = 0xc3;
pub const APPEND_STAGE: u8 = 0xc4;
pub const CMD_SLOWDOWN: u8 = 0x14;
pub const ADD: u8 = 0x80;
pub const REMOVE: u8 = 0x81;
pub const ADD_FULL: u8 = 0x85;

// --- person stages / depart flags ----------------------------------------------------
pub const STAGE_WALKING: i32 = 0x02;
pub const DEPARTFLAG_NOW: f64 = -3.0;

// --- lane / edge ----------------------------------------------------------------------
pub const LANE_LINK_NUMBER: u8 = 0x30;
pub const LANE_EDGE_ID: u8 = 0x31;

// --- traffic lights -------------------------------------------------------------------
pub const TL_RED_YELLOW_GREEN_STATE: u8 = 0x20;
pub const TL_PHASE_INDEX: u8 = 0x22;
pub const TL_PROGRAM: u8 = 0x23;
pub const TL_PHASE_DURATION: u8 = 0x24;
pub const TL_CONTROLLED_LANES: u8 = 0x26;
pub const TL_CONTROLLED_LINKS: u8 = 0x27;
pub const TL_CURRENT_PHASE: u8 = 0x28;
pub const TL_CURRENT_PROGRAM: u8 = 0x29;
pub const TL_NEXT_SWITCH: u8 = 0x2d;
pub const TL_SPENT_DURATION: u8 = 0x38;

// --- simulation -----------------------------------------------------------------------
pub const VAR_COLLISIONS: u8 = 0x23;
pub const VAR_DEPARTED_PERSONS_IDS: u8 = 0x25;
pub const VAR_ARRIVED_PERSONS_IDS: u8 = 0x27;
pub const VAR_TIME: u8 = 0x66;
pub const VAR_LOADED_VEHICLES_IDS: u8 = 0x72;
pub const VAR_DEPARTED_VEHICLES_IDS: u8 = 0x74;
pub const VAR_TELEPORT_STARTING_VEHICLES_IDS: u8 = 0x76;
pub const VAR_ARRIVED_VEHICLES_IDS: u8 = 0x7a;
pub const VAR_DELTA_T: u8 = 0x7b;
pub const VAR_NET_BOUNDING_BOX: u8 = 0x7c;
pub const VAR_MIN_EXPECTED_VEHICLES: u8 = 0x7d;
pub const VAR_COLLIDING_VEHICLES_IDS: u8 = 0x81;
pub const VAR_EMERGENCYSTOPPING_VEHICLES_IDS: u8 = 0x8a;
pub const VAR_PENDING_VEHICLES: u8 = 0x94;
