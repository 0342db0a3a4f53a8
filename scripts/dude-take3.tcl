# Dude Take 3: a door openin', crawlin' dude (thesis Ch. 5). Take 1's dude, plus fall-down; once
# walk-to-door is chosen it falls silent, the registry marks it disabled and later amputates it,
# and crawl-to-door, registered mid-run by a second asna process, gets the dude to the door on
# all fours. Run by itself:
#   asna scripts/dude-take3.tcl ?port host registry?
# (The second asna is this same file run as: asna scripts/dude-take3.tcl --crawler port host registry.)

source [file join [file dirname [info script]] dude-take1.tcl]
set ::dude-take3-script [file normalize [info script]]

proc crawlin-dude-skills {port host registry} {
    ASNA-become-skill $host $port $registry fall-down {{{dude-is-standing T}}} {{{}}} {{{dude-is-standing F}}}
}

proc crawlin-dude-crawl-skill {port host registry} {
    ASNA-become-skill $host $port $registry crawl-to-door {{{door-is-located T} {dude-is-standing F} {dude-is-at-door F}}} {{{dude-is-at-door T}}} {{{}}}
}

# The thesis' timeline (as in Take 2), with walk-to-door falling silent.
proc crawlin-dude-world {} {
    door-closin-dude-world
    world::takes locate-door 0
    world::takes put-down-glass 0
    world::takes stand-up 0
    world::falls-silent walk-to-door
    world::takes fall-down 0
    world::takes crawl-to-door 0
}

# Serves Tcl events until the script cond (evaluated at global level) is true.
proc world-wait-for {cond} {
    while {![uplevel #0 [list expr $cond]]} {
        after 20 {set ::world-waited 1}
        vwait ::world-waited
    }
}

proc agent-field {handle index} {
    foreach a [ASNA-agents -long] {
        if {[lindex $a 0] eq $handle} {return [lindex $a $index]}
    }
    return ""
}

# --- The second asna: crawl-to-door. It tells the first asna's world when it starts, over its
# stdout, and reports completion when the world says so on its stdin. While it starts it waits
# for the world's "ok", so a skill that is done at once reports completion before it answers
# its execute message: in lockstep the registry's next step then sees it.
proc crawler-main {port host registry} {
    fconfigure stdout -buffering line
    set ::crawler [crawlin-dude-crawl-skill $port $host $registry]
    puts "registered $::crawler"
    proc ::world::started {handle step} {
        puts "started $step"
        while {[gets stdin line] >= 0 && $line ne "ok"} {crawler-line $line}
    }
    fileevent stdin readable crawler-input
    vwait ::crawler-done
}

proc crawler-input {} {
    if {[gets stdin line] >= 0} {
        crawler-line $line
    } elseif {[eof stdin]} {
        set ::crawler-done 1
    }
}

proc crawler-line {line} {
    if {$line eq "complete"} {
        ASNA-skill-completed $::crawler
        puts "completed"
    }
}

# --- The first asna's side of the second one.
proc crawler-start {port host registry} {
    set cmd [list [info nameofexecutable] ${::dude-take3-script} --crawler $port $host $registry]
    set ::crawler-chan [open |$cmd r+]
    fconfigure ${::crawler-chan} -buffering line
    set ::crawler-handle ""
    fileevent ${::crawler-chan} readable crawler-output
    world-wait-for {${::crawler-handle} ne ""}
    dict set world::skills crawl-to-door [dict create handle remote add {{dude-is-at-door T}} delete {}]
    world::completes-with crawl-to-door crawler-complete
}

proc crawler-output {} {
    set chan ${::crawler-chan}
    if {[gets $chan line] < 0} {
        if {[eof $chan]} {fileevent $chan readable {}; set ::crawler-handle gone}
        return
    }
    switch -- [lindex $line 0] {
        registered {set ::crawler-handle [lindex $line 1]}
        started {world::started remote [lindex $line 1]; puts $chan ok}
        completed {set ::crawler-completed 1}
    }
}

proc crawler-complete {} {
    set ::crawler-completed 0
    puts ${::crawler-chan} complete
    world-wait-for {${::crawler-completed}}
}

proc dude-take3 {port host registry {budget 80}} {
    set registry [world::connect $host $port $registry]
    puts "Dude Take 3: a door openin', crawlin' dude, registry $registry"
    set u [door-closin-dude-uagent $port $host $registry]
    dude-parameters $u
    # Quick pings, so the silent skill is noticed in a second; no amputation until we allow it.
    foreach {p v} {ping-interval 0.2 ping-timeout 1.5 ping-misses 1000} {
        ASNA-send $u [list ASNR-set $p $v]
    }
    door-closin-dude-goals $port $host $registry
    door-closin-dude-sensors $port $host $registry
    door-closin-dude-skills $port $host $registry crawlin-dude-skills
    crawlin-dude-world
    set walk [world::handle walk-to-door]

    # The steps run only when asked, so the fault lands at the same step in every run.
    while {"walk-to-door" ni [world::choices] && [ASNA-send $u {ASNR-spread-for 1}] < $budget} {}
    ASNA-send $u {ASNR-spread-for 1}
    # The registry marks a silent agent disabled when its ping times out, and pings it again.
    world-wait-for "\[agent-field $walk 5\] >= 2"
    puts "          the registry has marked walk-to-door disabled"
    ASNA-send $u {ASNR-spread-for 1}
    crawler-start $port $host $registry
    puts "          a second asna registered crawl-to-door"
    ASNA-send $u {ASNR-spread-for 1}
    ASNA-send $u {ASNR-set ping-misses 2}
    world-wait-for "\[agent-field $walk 0\] eq {}"
    puts "          the registry has amputated walk-to-door"

    set ok [world::run-until $u door-is-open T $budget]
    world::end-log
    puts "the dude chose: [join [world::choices] {, }]"
    close ${::crawler-chan}
    puts "logs: [world::log-files $registry]"
    return $ok
}

if {[info exists ::argv0] && [info script] eq $::argv0} {
    if {[lindex $::argv 0] eq "--crawler" && [llength $::argv] == 4} {
        crawler-main {*}[lrange $::argv 1 end]
        exit 0
    }
    lassign [world::arguments {port host registry} [list $::asna::daemon_port $::asna::daemon_host dude-take3]] port host registry
    exit [expr {[dude-take3 $port $host $registry] ? 0 : 1}]
}
