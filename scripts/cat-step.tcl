# The cat walk cycle fragment (thesis Ch. 5, after Gallistel 1980): five sensors, two reflexes,
# and the thesis' event script, sent from the console as the thesis did. Run by itself:
#   asna scripts/cat-step.tcl ?port machine registry?
# The registry's JSONL then holds every value the thesis logged.

source [file join [file dirname [info script]] world.tcl]

proc cat-step {port machine registry} {
    set u [ASNA-become-unregistered-agent $machine $port $registry]
    ASNA-become-sensor $machine $port $registry tap-on-foot F
    ASNA-become-sensor $machine $port $registry leg-in-swing-phase F
    ASNA-become-sensor $machine $port $registry leg-in-stance-phase F
    ASNA-become-sensor $machine $port $registry leg-is-lifted F
    ASNA-become-sensor $machine $port $registry leg-is-extended F
    ASNA-become-skill $machine $port $registry flexion-reflex {{{tap-on-foot T} {leg-in-swing-phase T}}} {{{leg-is-lifted T}}}
    ASNA-become-skill $machine $port $registry extension-reflex {{{tap-on-foot T} {leg-in-stance-phase T}}} {{{leg-is-extended T}}}
    return $u
}

# The thesis' session: sensor changes, completions and spreads, in the logged order.
proc cat-step-session {u} {
    set script {
        spread 10
        sense tap-on-foot T   spread 1
        sense tap-on-foot F   spread 10
        sense tap-on-foot T   spread 10
        sense tap-on-foot F   spread 2
        sense leg-in-swing-phase T   spread 2
        sense tap-on-foot T   spread 1
        sense leg-is-lifted T   complete flexion-reflex   sense leg-is-lifted F   spread 2
        sense tap-on-foot F   spread 2
        sense leg-in-swing-phase F   spread 2
        sense leg-in-stance-phase T   spread 2
        sense tap-on-foot T   spread 2
        sense leg-is-extended T   complete extension-reflex
    }
    while {[llength $script] > 0} {
        set script [lassign $script what arg]
        switch -- $what {
            spread {
                set n [ASNA-send $u [list ASNR-spread-for $arg]]
                world::say [format "step %3d" $n]
            }
            sense {set script [lassign $script value]; world::sense $arg $value}
            complete {
                ASNA-skill-completed [world::handle $arg]
                world::say "          $arg completed"
            }
        }
    }
}

proc cat-step-run {port machine registry} {
    set world::actor "the cat"
    set registry [world::connect $machine $port $registry]
    puts "The cat walk cycle fragment, registry $registry"
    set u [cat-step $port $machine $registry]
    cat-step-session $u
    world::end-log
    set chosen [world::choices]
    puts "the cat chose: [join $chosen {, }]"
    puts "logs: [world::log-files $registry]"
    if {$chosen ne {flexion-reflex extension-reflex}} {
        puts "expected flexion-reflex, then extension-reflex: FAILED"
        return 0
    }
    puts "flexion-reflex at step [lindex $world::selected 0 0], extension-reflex at step [lindex $world::selected 1 0]"
    return 1
}

if {[info exists ::argv0] && [info script] eq $::argv0} {
    lassign [world::arguments {port machine registry} [list $::asna::daemon_port $::asna::daemon_host cat-step]] port machine registry
    exit [expr {[cat-step-run $port $machine $registry] ? 0 : 1}]
}
