pub fn write(_: &std::path::Path, _: super::scenarios::MultiArmScenario) {}
