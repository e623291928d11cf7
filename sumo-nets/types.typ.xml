<?xml version="1.0" encoding="UTF-8"?>
<!--
    Edge types shared by all tat-sumo towns (sumo-nets/<town>/<town>.netccfg loads this file).

    Widths are lane widths in metres; sidewalkWidth > 0 makes netconvert add a sidewalk
    (a lane allowing only pedestrians) on the right of every edge of that type, and takes
    pedestrians off the road lanes. Types without sidewalkWidth have no sidewalk.
    Speeds: urban 13.89 m/s (50 km/h), urban ring / rural links 16.67 (60 km/h),
    rural main roads 22.22 (80 km/h), motorway 27.78 (100 km/h) and 33.33 (120 km/h).
    priority decides right of way at priority junctions (higher = major road).
-->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <!-- urban -->
    <type id="local"        numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <type id="avenue2"      numLanes="2" speed="13.89" width="3.20" priority="5" sidewalkWidth="2.50"/>
    <type id="ring3"        numLanes="3" speed="16.67" width="3.50" priority="7" sidewalkWidth="2.50"/>
    <!-- downtown (town10): wide sidewalks -->
    <type id="downtown"     numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="3.00"/>
    <type id="downtown_av2" numLanes="2" speed="13.89" width="3.20" priority="5" sidewalkWidth="3.00"/>
    <type id="downtown_av3" numLanes="3" speed="13.89" width="3.20" priority="6" sidewalkWidth="3.50"/>
    <!-- rural (town07): narrow lanes, no sidewalks outside the village -->
    <type id="village"      numLanes="1" speed="13.89" width="3.00" priority="3" sidewalkWidth="1.50"/>
    <type id="rural"        numLanes="1" speed="22.22" width="3.00" priority="4" disallow="pedestrian"/>
    <type id="rural_minor"  numLanes="1" speed="16.67" width="3.00" priority="2" disallow="pedestrian"/>
    <!-- link roads between a town and a motorway ramp terminal: no pedestrians -->
    <type id="connector"    numLanes="2" speed="16.67" width="3.50" priority="4" disallow="pedestrian bicycle"/>
    <!-- motorways (one-way carriageways) and their ramps -->
    <type id="motorway2"    numLanes="2" speed="27.78" width="3.50" priority="10" oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="motorway3"    numLanes="3" speed="33.33" width="3.50" priority="10" oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="ramp"         numLanes="1" speed="22.22" width="3.50" priority="8"  oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="turnloop"     numLanes="2" speed="16.67" width="3.50" priority="9"  oneway="true" disallow="pedestrian bicycle moped"/>
</types>
