# Maes' robot sprayer/sander (thesis Ch. 5, after Maes 1989 / Charniak & McDermott): sand the
# board and spray-paint itself. Run by itself:
#   asna scripts/dtrt.tcl ?host port registry?
# It runs in the registry's `effects` semantics with a world that answers each skill 2 to 8 steps
# after it starts (with answers after one step the thesis' semantics dithers with the sander).

source [file join [file dirname [info script]] world.tcl]

proc dtrt-example {host port registry} {
    ASNA-become-goal $host $port $registry board-sanded T
    ASNA-become-goal $host $port $registry self-painted T
    ASNA-become-sensor $host $port $registry sprayer-somewhere T
    ASNA-become-sensor $host $port $registry sprayer-in-hand F
    ASNA-become-sensor $host $port $registry sander-somewhere T
    ASNA-become-sensor $host $port $registry sander-in-hand F
    ASNA-become-sensor $host $port $registry board-somewhere T
    ASNA-become-sensor $host $port $registry board-in-hand F
    ASNA-become-sensor $host $port $registry hand-is-empty T
    ASNA-become-sensor $host $port $registry operational T
    ASNA-become-sensor $host $port $registry self-painted F
    ASNA-become-sensor $host $port $registry board-sanded F
    ASNA-become-sensor $host $port $registry board-in-vise F
    ASNA-become-skill $host $port $registry pick-up-sprayer {{{sprayer-somewhere T} {hand-is-empty T}}} {{{sprayer-in-hand T}}} {{{sprayer-somewhere F} {hand-is-empty F}}}
    ASNA-become-skill $host $port $registry pick-up-sander {{{sander-somewhere T} {hand-is-empty T}}} {{{sander-in-hand T}}} {{{sander-somewhere F} {hand-is-empty F}}}
    ASNA-become-skill $host $port $registry pick-up-board {{{board-somewhere T} {hand-is-empty T}}} {{{board-in-hand T}}} {{{board-somewhere F} {hand-is-empty F}}}
    ASNA-become-skill $host $port $registry put-down-sprayer {{{sprayer-in-hand T}}} {{{sprayer-somewhere T} {hand-is-empty T}}} {{{sprayer-in-hand F}}}
    ASNA-become-skill $host $port $registry put-down-sander {{{sander-in-hand T}}} {{{sander-somewhere T} {hand-is-empty T}}} {{{sander-in-hand F}}}
    ASNA-become-skill $host $port $registry put-down-board {{{board-in-hand T}}} {{{board-somewhere T} {hand-is-empty T}}} {{{board-in-hand F}}}
    ASNA-become-skill $host $port $registry sand-board-in-hand {{{operational T} {board-in-hand T} {sander-in-hand T}}} {{{board-sanded T}}} {{{}}}
    ASNA-become-skill $host $port $registry sand-board-in-vise {{{operational T} {board-in-vise T} {sander-in-hand T}}} {{{board-sanded T}}} {{{}}}
    ASNA-become-skill $host $port $registry spray-paint-self {{{operational T} {sprayer-in-hand T}}} {{{self-painted T}}} {{{operational F}}}
    ASNA-become-skill $host $port $registry place-board-in-vise {{{board-in-hand T}}} {{{hand-is-empty T} {board-in-vise T}}} {{{board-in-hand F}}}
}

proc dtrt-world {} {
    foreach {skill n} {
        pick-up-sprayer 2 pick-up-sander 2 pick-up-board 2
        put-down-sprayer 2 put-down-sander 3 put-down-board 2
        sand-board-in-hand 6 sand-board-in-vise 8 spray-paint-self 5 place-board-in-vise 4
    } {
        world::takes $skill $n
    }
}

proc dtrt-run {host port registry {budget 200}} {
    set world::actor "the robot"
    set registry [world::connect $host $port $registry]
    puts "The robot sprayer/sander, registry $registry"
    dtrt-example $host $port $registry
    set u [ASNA-become-unregistered-agent $host $port $registry]
    ASNA-send $u {ASNR-set semantics effects}
    dtrt-world
    set n 0
    while {!([world::value board-sanded] eq "T" && [world::value self-painted] eq "T") && $n < $budget} {
        set n [ASNA-send $u {ASNR-spread-for 1}]
    }
    world::end-log
    puts "the robot chose: [join [world::choices] {, }]"
    puts "logs: [world::log-files $registry]"
    if {[world::value board-sanded] ne "T" || [world::value self-painted] ne "T"} {
        puts "board-sanded [world::value board-sanded], self-painted [world::value self-painted] after $n steps: FAILED"
        return 0
    }
    puts "board-sanded T and self-painted T after $n steps"
    return 1
}

if {[info exists ::argv0] && [info script] eq $::argv0} {
    lassign [world::arguments {host port registry} [list $::asna::daemon_host $::asna::daemon_port dtrt]] host port registry
    exit [expr {[dtrt-run $host $port $registry] ? 0 : 1}]
}
