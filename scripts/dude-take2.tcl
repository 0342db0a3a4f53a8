# Dude Take 2: a door openin', window closin' dude (thesis Ch. 5). Take 1's dude, plus a window
# it wants closed; walking to the door takes long, and on the way the dude passes the window and
# closes it while still walking. Run by itself:
#   asna scripts/dude-take2.tcl ?port host registry?

source [file join [file dirname [info script]] dude-take1.tcl]

proc window-closin-dude-goals {port host registry} {
    ASNA-become-goal $host $port $registry window-is-open F
}

proc window-closin-dude-sensors {port host registry} {
    ASNA-become-sensor $host $port $registry window-is-located T
    ASNA-become-sensor $host $port $registry window-is-open T
    ASNA-become-sensor $host $port $registry dude-is-at-window F
}

proc window-closin-dude-skills {port host registry} {
    ASNA-become-skill $host $port $registry close-window {{{dude-is-at-window T} {window-is-located T} {window-is-open T}}} {{{}}} {{{window-is-open F}}}
}

# The thesis' timeline: walking takes twelve steps, and ten steps into it the dude is at the
# window; the other skills are done at the end of the step that chose them.
proc window-closin-dude-world {} {
    door-closin-dude-world
    world::takes locate-door 0
    world::takes put-down-glass 0
    world::takes stand-up 0
    world::takes walk-to-door 12
    world::while-running walk-to-door 10 {world::sense dude-is-at-window T}
    world::takes close-window 0
}

proc dude-take2 {port host registry {budget 80}} {
    set registry [world::connect $host $port $registry]
    puts "Dude Take 2: a door openin', window closin' dude, registry $registry"
    set u [door-closin-dude-uagent $port $host $registry]
    dude-parameters $u
    door-closin-dude-goals $port $host $registry
    window-closin-dude-goals $port $host $registry
    door-closin-dude-sensors $port $host $registry
    window-closin-dude-sensors $port $host $registry
    door-closin-dude-skills $port $host $registry
    window-closin-dude-skills $port $host $registry
    window-closin-dude-world
    set ok [world::run-until $u door-is-open T $budget]
    world::end-log
    puts "the dude chose: [join [world::choices] {, }]"
    if {[world::value window-is-open] ne "F"} {
        puts "but the window is still open: FAILED"
        set ok 0
    }
    puts "logs: [world::log-files $registry]"
    return $ok
}

if {[info exists ::argv0] && [info script] eq $::argv0} {
    lassign [world::arguments {port host registry} [list $::asna::daemon_port $::asna::daemon_host dude-take2]] port host registry
    exit [expr {[dude-take2 $port $host $registry] ? 0 : 1}]
}
