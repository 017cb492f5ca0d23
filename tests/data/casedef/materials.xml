<?xml version="1.0" encoding="UTF-8" ?>
<!-- Material library for the casedef reader tests (propertyfile path="materials"). -->
<materials>
    <property name="steel">
        <Young_Modulus value="2.1e11" units_comment="Pa" />
        <PoissonRatio value="0.3" />
        <Restitution_Coefficient value="0.8" />
        <Kfric value="0.35" />
        <Sfric value="0.45" />
    </property>
    <_property name="disabled" />
</materials>
