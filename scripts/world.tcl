# world.tcl: a small simulated world for the thesis' scenarios, standing in for the graphics
# program the thesis drove its dude with. It holds the truth of every proposition; the sensors
# report what it holds; a skill's body tells the world it started, and its effects (its add list,
# then its delete list) happen a given number of steps later, driven by the registry's per-step
# ticks in lockstep, after which the skill reports completion. So every run is reproducible.
#
# Source it before the scenario's procs: it wraps ASNA-become-sensor and ASNA-become-skill so that
# the thesis' procs run as printed and the world still learns every sensor and skill.

namespace eval ::world {
    variable truth [dict create]    ;# proposition -> value
    variable sensors [dict create]  ;# proposition -> sensor agent
    variable skills [dict create]   ;# skill -> dict: handle add delete
    variable steps [dict create]    ;# skill -> steps its effects take (absent: the script completes it)
    variable silent {}              ;# skills that fall silent once they start
    variable during {}              ;# {skill offset script}: world events while a skill runs
    variable running {}             ;# {due skill start}
    variable finished {}            ;# {step skill}, in order
    variable selected {}            ;# {step skill}, in order
    variable completer [dict create] ;# skill -> script that reports its completion
    variable step 0
    variable control ""
    variable quiet 0
    variable actor "the dude"       ;# who chooses, in the story
}

# A {proposition value} pair: two words (a list of two pairs has two elements too).
proc world::is-pair {x} {
    expr {[llength $x] == 2 && [llength [lindex $x 0]] == 1 && [llength [lindex $x 1]] == 1}
}

# The thesis' lists, with or without their extra braces, as a plain list of pairs.
proc world::pairs {list} {
    if {[world::is-pair $list]} {return [list $list]}
    while {[llength $list] == 1 && ![world::is-pair [lindex $list 0]]} {
        set list [lindex $list 0]
    }
    return $list
}

proc world::say {text} {
    variable quiet
    if {!$quiet} {puts $text; flush stdout}
}

proc world::install {} {
    if {[info commands ::world::real-become-skill] ne ""} return
    rename ::ASNA-become-sensor ::world::real-become-sensor
    rename ::ASNA-become-skill ::world::real-become-skill
    proc ::ASNA-become-sensor {host port registry proposition value args} {
        set h [world::real-become-sensor $host $port $registry $proposition $value {*}$args]
        dict set world::truth $proposition $value
        dict set world::sensors $proposition $h
        return $h
    }
    proc ::ASNA-become-skill {host port registry name condition add args} {
        set delete {}
        if {[llength $args] % 2 == 1} {set args [lassign $args delete]}
        if {![dict exists $args -body]} {
            lappend args -body {main [list world::started [self] $step]}
        }
        set h [world::real-become-skill $host $port $registry $name $condition $add $delete {*}$args]
        dict set world::skills $name [dict create handle $h add [world::pairs $add] \
            delete [world::pairs $delete]]
        return $h
    }
}

# Connects the world to a registry that has not run yet, as a control agent that gets every
# step's tick, and puts the registry in lockstep. A registry begins a new run once its last agent
# has left, so `name` is fresh unless another script is using it; then the world takes name-2,
# name-3, ... instead. Returns the registry's name; the world's agent is in world::control.
proc world::connect {host port name} {
    variable control
    for {set i 1} {$i < 100} {incr i} {
        set registry [expr {$i == 1 ? $name : "$name-$i"}]
        set control [ASNA-become-unregistered-agent $host $port $registry \
            -on-tick {main [list world::tick $step]}]
        if {[ASNA-send $control {ASNR-get step}] == 0} {
            ASNA-send $control {ASNR-set lockstep on}
            return $registry
        }
        ASNA-kill $control
    }
    error "no fresh registry named $name or $name-2 ... $name-99"
}

# The end of a run: the registry stops logging, so its log holds the experiment and not the
# agents' departures (their order and timing depend on how the processes exit), and two runs
# give identical logs.
proc world::end-log {} {
    ASNA-send $world::control {ASNR-set logging off}
}

# How many steps skill's effects take after it starts (0: at the end of the step that chose it).
proc world::takes {skill n} {dict set world::steps $skill $n}
# skill answers its execute message, then falls silent (Take 3's walk-to-door).
proc world::falls-silent {skill} {lappend world::silent $skill}
# script runs in the world offset steps after skill starts, if it is still running.
proc world::while-running {skill offset script} {lappend world::during [list $skill $offset $script]}
# How a skill's completion is reported (default: ASNA-skill-completed from its agent).
proc world::completes-with {skill script} {dict set world::completer $skill $script}

proc world::value {proposition} {
    if {[dict exists $world::truth $proposition]} {return [dict get $world::truth $proposition]}
    return ""
}

# The world changes: the sensor for proposition (if any) reports it.
proc world::sense {proposition value} {
    variable truth
    variable sensors
    set old [world::value $proposition]
    dict set truth $proposition $value
    if {$old ne $value && [dict exists $sensors $proposition]} {
        ASNA-set-sensor [dict get $sensors $proposition] $value
        world::say "          $proposition is now $value"
    }
}

proc world::handle {skill} {dict get $world::skills $skill handle}

# A skill's body calls this when the registry tells it to execute.
proc world::started {handle step} {
    variable skills
    variable running
    set skill ""
    dict for {name info} $skills {
        if {[dict get $info handle] eq $handle} {set skill $name}
    }
    set world::step $step
    lappend world::selected [list $step $skill]
    world::say [format "step %3d: %s chose %s" $step $world::actor $skill]
    if {$skill in $world::silent} {
        world::say "          $skill falls silent: it will not answer the registry again"
        ASNA-disable $handle
        return
    }
    if {![dict exists $world::steps $skill]} return
    set n [dict get $world::steps $skill]
    if {$n == 0} {
        world::finish $skill
    } else {
        lappend running [list [expr {$step + $n}] $skill $step]
    }
}

# The registry's tick after each step (lockstep: the next step waits for our answer).
proc world::tick {step} {
    variable running
    set world::step $step
    foreach event $world::during {
        lassign $event skill offset script
        foreach r $running {
            if {[lindex $r 1] eq $skill && [lindex $r 2] + $offset == $step} {
                namespace eval ::world $script
            }
        }
    }
    set due {}
    set still {}
    foreach r $running {
        if {[lindex $r 0] <= $step} {lappend due [lindex $r 1]} else {lappend still $r}
    }
    set running $still
    foreach skill $due {world::finish $skill}
}

# The skill's effects happen, then it reports completion.
proc world::finish {skill} {
    set info [dict get $world::skills $skill]
    world::say [format "step %3d: %s is done" $world::step $skill]
    foreach pv [concat [dict get $info add] [dict get $info delete]] {
        world::sense {*}$pv
    }
    lappend world::finished [list $world::step $skill]
    if {[dict exists $world::completer $skill]} {
        uplevel #0 [dict get $world::completer $skill]
    } else {
        ASNA-skill-completed [dict get $info handle]
    }
}

# Spreads one step at a time until proposition has value, then one step more so the registry
# sees the goal achieved. Prints the verdict; returns 1 on success, 0 if budget steps ran out.
proc world::run-until {uagent proposition value budget} {
    set n 0
    while {[world::value $proposition] ne $value && $n < $budget} {
        set n [ASNA-send $uagent {ASNR-spread-for 1}]
        set world::step $n
    }
    if {[world::value $proposition] ne $value} {
        puts "$proposition did not become $value within $budget steps: FAILED"
        return 0
    }
    set n [ASNA-send $uagent {ASNR-spread-for 1}]
    puts "$proposition $value after $n steps"
    return 1
}

# Where the registry writes its logs, as it says itself (its daemon's ASN_LOG_DIR, whatever
# this script's own environment holds).
proc world::log-files {registry} {
    join [ASNA-send $world::control {ASNR-get log-files}] " and "
}

# The chosen skills in order, e.g. "locate-door put-down-glass stand-up".
proc world::choices {} {
    set out {}
    foreach s $world::selected {lappend out [lindex $s 1]}
    return $out
}

# The command line of a scenario's main: none (the defaults), or the three words of `order`
# (port, host and registry, in the scenario's own order). --help prints the usage (status 0);
# anything else, a port that is not a number from 1 to 65535 included (the words swapped, say),
# prints it on stderr with status 2, before any agent is made.
proc world::arguments {order defaults} {
    set usage "usage: asna $::argv0 ?[join $order { }]?"
    if {$::argv in {--help -h}} {
        puts $usage
        exit 0
    }
    if {[llength $::argv] == 0} {return $defaults}
    if {[llength $::argv] == [llength $order]} {
        set port [lindex $::argv [lsearch $order port]]
        if {[string is digit -strict $port] && $port >= 1 && $port <= 65535} {return $::argv}
        puts stderr "$::argv0: the port must be a number from 1 to 65535, not \"$port\""
    }
    puts stderr $usage
    exit 2
}

world::install
