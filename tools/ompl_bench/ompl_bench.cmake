# filled by the OMPL benchmark work
