# Dude Take 1: a door-openin' dude (thesis Ch. 5). The procs are the thesis' own, as printed
# (their OCR damage repaired; the networks are those of the spec's scenarios). Run by itself:
#   asna scripts/dude-take1.tcl ?port host registry?
# It prints what the dude chose step by step, where the logs are, and a verdict; exit status 0
# when the door is open, 1 when it is not within the step budget.

source [file join [file dirname [info script]] world.tcl]

proc door-closin-dude-uagent {port host registry} {
    ASNA-become-unregistered-agent $host $port $registry
}

proc door-closin-dude-goals {port host registry} {
    ASNA-become-goal $host $port $registry door-is-open T
}

proc door-closin-dude-sensors {port host registry} {
    ASNA-become-sensor $host $port $registry door-is-viewable T
    ASNA-become-sensor $host $port $registry door-is-located F
    ASNA-become-sensor $host $port $registry door-is-open F
    ASNA-become-sensor $host $port $registry glass-is-in-hand T
    ASNA-become-sensor $host $port $registry a-hand-is-free F
    ASNA-become-sensor $host $port $registry dude-is-sitting T
    ASNA-become-sensor $host $port $registry dude-is-standing F
    ASNA-become-sensor $host $port $registry dude-is-at-chair T
    ASNA-become-sensor $host $port $registry dude-is-at-door F
}

# `also`, if given, is a command run with port host registry after sit-down is registered: Take 3
# adds fall-down there, where the thesis' log lists it.
proc door-closin-dude-skills {port host registry {also {}}} {
    ASNA-become-skill $host $port $registry locate-door {{{door-is-viewable T} {door-is-located F}}} {{{door-is-located T}}} {{{}}}
    ASNA-become-skill $host $port $registry walk-to-door {{{door-is-located T} {dude-is-standing T} {dude-is-at-door F}}} {{{dude-is-at-door T}}} {{{}}}
    ASNA-become-skill $host $port $registry open-door {{{dude-is-at-door T} {door-is-located T} {door-is-open F}}} {{{door-is-open T}}} {{{}}}
    ASNA-become-skill $host $port $registry close-door {{{dude-is-at-door T} {door-is-located T} {door-is-open F}}} {{{}}} {{{door-is-open F}}}
    ASNA-become-skill $host $port $registry stand-up {{{dude-is-standing F} {a-hand-is-free T}}} {{{dude-is-standing T}}} {{{}}}
    ASNA-become-skill $host $port $registry sit-down {{{dude-is-sitting F}}} {{{dude-is-sitting T}}} {{{}}}
    if {$also ne {}} {{*}$also $port $host $registry}
    ASNA-become-skill $host $port $registry pick-up-glass {{{glass-is-in-hand F} {a-hand-is-free T}}} {{{glass-is-in-hand T}}} {{{a-hand-is-free F}}}
    ASNA-become-skill $host $port $registry put-down-glass {{{glass-is-in-hand T}}} {{{a-hand-is-free T}}} {{{glass-is-in-hand F}}}
}

# How long each skill takes in the world: the timeline of the thesis' logged run.
proc door-closin-dude-world {} {
    world::takes locate-door 4
    world::takes put-down-glass 3
    world::takes stand-up 3
    world::takes walk-to-door 4
    world::takes open-door 0
    world::takes close-door 1
    world::takes sit-down 2
    world::takes pick-up-glass 2
}

# The thesis' global parameters (the registry's defaults, set so the log shows them).
proc dude-parameters {uagent} {
    foreach {p v} {gamma 70 phi 20 delta 50 pi 20 theta 45} {
        ASNA-send $uagent [list ASNR-set $p $v]
    }
}

# The whole scenario; returns 1 when the door is open.
proc dude-take1 {port host registry {budget 60}} {
    set registry [world::connect $host $port $registry]
    puts "Dude Take 1: a door-openin' dude, registry $registry"
    set u [door-closin-dude-uagent $port $host $registry]
    dude-parameters $u
    door-closin-dude-goals $port $host $registry
    door-closin-dude-sensors $port $host $registry
    door-closin-dude-skills $port $host $registry
    door-closin-dude-world
    set ok [world::run-until $u door-is-open T $budget]
    world::end-log
    puts "the dude chose: [join [world::choices] {, }]"
    puts "logs: [world::log-files $registry]"
    return $ok
}

if {[info exists ::argv0] && [info script] eq $::argv0} {
    lassign [world::arguments {port host registry} [list $::asna::daemon_port $::asna::daemon_host dude-take1]] port host registry
    exit [expr {[dude-take1 $port $host $registry] ? 0 : 1}]
}
