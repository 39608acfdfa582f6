// Must NOT compile: 'substep' is not a setting (it is 'substeps'). test/package/run.js checks
// that tsc fails and names the misspelt key, so the shipped types really constrain settings.
import { createPhysicsWorld } from 'bitphys'

createPhysicsWorld({ dt: 1 / 60, substep: 8 })
