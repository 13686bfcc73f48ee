# Tests of renderings/.
