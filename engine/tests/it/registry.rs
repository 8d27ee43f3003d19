//! Every registered system against the engine's own limits: a state fits a `Coords`, and
//! what the model hands out has as many coordinates as the system names.

use scorelife_engine::coords::MAX_DIM;
use scorelife_engine::cost::Cost;
use scorelife_engine::systems::SystemId;

#[test]
fn every_system_s_state_fits_and_matches_its_coordinates() {
    for system in SystemId::ALL {
        let names = system.spec().coordinates.len();
        assert!(
            (1..=MAX_DIM).contains(&names),
            "{}: {names} coordinates",
            system.id()
        );
        let actions = (system.descriptor().default_actions)();
        let model = system.model(actions, Cost::Reward, 0.8, 10);
        for seed in 0..5 {
            let state = model.reset(seed);
            assert_eq!(state.len(), names, "{} reset({seed})", system.id());
        }
    }
}
