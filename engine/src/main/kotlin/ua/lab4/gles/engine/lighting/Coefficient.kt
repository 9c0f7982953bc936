package ua.lab4.gles.engine.lighting

/**
 * The workbench's six numbers, each with its symbol, its range and the one rule every front end follows (the app's
 * sliders, the preview's keys, `shots`' options): moving a coefficient switches its term on, so the change always
 * shows. Ka switches ambient on, Kd diffuse, Ks and p specular; kq switches F(D) on above 0 and off at 0; I switches
 * nothing (it scales the light of every term). The ranges are written here only: [LightingControls] refuses values
 * outside them, the sliders' scale, the preview's keys and `shots`' options (its help text pinned by ShotsCommandTest)
 * read them.
 */
public enum class Coefficient(
    /** The symbol the theory and the UI use: Ka, Kd, Ks, p, kq, I. */
    public val symbol: String,
    public val min: Float,
    public val max: Float
) {
    KA("Ka", 0f, 1f),
    KD("Kd", 0f, 1f),
    KS("Ks", 0f, 1f),
    SHININESS("p", 1f, 1000f),
    KQ("kq", 0f, 2f),
    INTENSITY("I", 0f, 5f);

    /** The range as messages and help texts write it: "0-1", "1-1000". */
    public val range: String get() = "${plain(min)}-${plain(max)}"

    /** Whether [value] is a finite number within [min]..[max]. */
    public fun accepts(value: Float): Boolean = value.isFinite() && value in min..max

    /** [value] brought into [min]..[max] (NaN to [min]). */
    public fun clamp(value: Float): Float = if (value.isNaN()) min else value.coerceIn(min, max)

    /** This coefficient's value in [controls]. */
    public fun of(controls: LightingControls): Float = when (this) {
        KA -> controls.ka
        KD -> controls.kd
        KS -> controls.ks
        SHININESS -> controls.shininess
        KQ -> controls.kq
        INTENSITY -> controls.intensity
    }

    /**
     * [controls] with this coefficient at [value] and its term switched on (see the class comment). Throws
     * IllegalArgumentException naming the value when it is outside the range ([accepts]).
     */
    public fun set(controls: LightingControls, value: Float): LightingControls {
        require(accepts(value)) { refusal(value) }
        return when (this) {
            KA -> controls.copy(ka = value, ambientOn = true)
            KD -> controls.copy(kd = value, diffuseOn = true)
            KS -> controls.copy(ks = value, specularOn = true)
            SHININESS -> controls.copy(shininess = value, specularOn = true)
            KQ -> controls.copy(kq = value, attenuationOn = value > 0f)
            INTENSITY -> controls.copy(intensity = value)
        }
    }

    /** The one message for [value] outside the range, starting with the symbol: "kq must be 0-2 (got 5.0)". */
    public fun refusal(value: Float): String = "$symbol must be $range (got $value)"

    public companion object {
        /** [x] without a trailing ".0" when it is whole (1000, not 1000.0), for messages and help texts. */
        public fun plain(x: Float): String = if (x == x.toInt().toFloat()) x.toInt().toString() else x.toString()
    }
}
