model: planar-2link
? [costs]
: 1
