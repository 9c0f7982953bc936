package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.joml.Vector3fc
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelChoices
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * One mode's [LightingControls] as named entries under a prefix (`controls.<MODE>.`), [LabSnapshotCodec]'s part
 * for them: the six coefficients as floats (`ka`, `kd`, `ks`, `shininess`, `kq`, `intensity`), the switches as
 * booleans (`ambientOn`, `diffuseOn`, `specularOn`, `attenuationOn`, `ambientFollowsLight`), the colours as
 * three floats each (`lightColor`; `surfaceColor`, left out when the objects keep their own), and each
 * [ModelOption] of [ModelOption.ALL] under its id as its value's word (`reflection` = `blinn`). A new option is
 * saved and read with no change here; one missing from what was saved reads as its default.
 */
internal object SavedControls {
    /** The six coefficients' names, in [LightingControls]' order. */
    private val COEFFICIENTS = listOf("ka", "kd", "ks", "shininess", "kq", "intensity")

    /** The four term switches' names. */
    private val SWITCHES = listOf("ambientOn", "diffuseOn", "specularOn", "attenuationOn")
    private const val LIGHT_COLOR = "lightColor"
    private const val SURFACE_COLOR = "surfaceColor"
    private const val AMBIENT_FOLLOWS = "ambientFollowsLight"

    /** Every name but the options' ids, which must differ from them (SavedControlsTest checks), in [write]'s order. */
    val FIELDS: List<String> = COEFFICIENTS + SWITCHES + listOf(LIGHT_COLOR, SURFACE_COLOR, AMBIENT_FOLLOWS)

    /** Writes [c]'s entries, each key [prefix] + its name, in [FIELDS]' order, then [ModelOption.ALL]'s. */
    fun write(c: LightingControls, prefix: String, sink: LabSnapshotCodec.Sink) {
        val k = floatArrayOf(c.ka, c.kd, c.ks, c.shininess, c.kq, c.intensity)
        for (i in k.indices) sink.putFloat(prefix + COEFFICIENTS[i], k[i])
        val on = booleanArrayOf(c.ambientOn, c.diffuseOn, c.specularOn, c.attenuationOn)
        for (i in on.indices) sink.putBoolean(prefix + SWITCHES[i], on[i])
        sink.putFloats(prefix + LIGHT_COLOR, c.lightColor.floats())
        c.surfaceColor?.let { sink.putFloats(prefix + SURFACE_COLOR, it.floats()) }
        sink.putBoolean(prefix + AMBIENT_FOLLOWS, c.ambientFollowsLight)
        for (option in ModelOption.ALL) {
            sink.putString(prefix + option.id, option.words[option.values.indexOf(c.options[option])])
        }
    }

    /** Whether [source] holds any of the entries under [prefix] (any option id included). */
    fun present(source: LabSnapshotCodec.Source, prefix: String): Boolean =
        (FIELDS + ModelOption.ALL.map { it.id }).any { name ->
            val key = prefix + name
            source.float(key) != null || source.floats(key) != null || source.boolean(key) != null ||
                source.string(key) != null
        }

    /**
     * The controls under [prefix], or null when a field is missing or of the wrong kind, a value is out of
     * [LightingControls]' ranges, a colour is not three floats or an option's word is not one of its words.
     */
    fun read(source: LabSnapshotCodec.Source, prefix: String): LightingControls? {
        val k = FloatArray(COEFFICIENTS.size) { source.float(prefix + COEFFICIENTS[it]) ?: return null }
        val on = BooleanArray(SWITCHES.size) { source.boolean(prefix + SWITCHES[it]) ?: return null }
        val light = color(source.floats(prefix + LIGHT_COLOR)) ?: return null
        val surface = source.floats(prefix + SURFACE_COLOR)?.let { color(it) ?: return null }
        val follows = source.boolean(prefix + AMBIENT_FOLLOWS) ?: return null
        var options = ModelChoices.DEFAULT
        for (option in ModelOption.ALL) {
            val word = source.string(prefix + option.id) ?: continue
            options = options.with(option.values.getOrNull(option.words.indexOf(word)) ?: return null)
        }
        return runCatching {
            LightingControls(
                ka = k[0], kd = k[1], ks = k[2], shininess = k[3], kq = k[4], intensity = k[5],
                ambientOn = on[0], diffuseOn = on[1], specularOn = on[2], attenuationOn = on[3],
                lightColor = light,
                surfaceColor = surface,
                ambientFollowsLight = follows,
                options = options
            )
        }.getOrNull()
    }

    private fun Vector3fc.floats() = floatArrayOf(x(), y(), z())

    private fun color(rgb: FloatArray?): Vector3f? = rgb?.takeIf { it.size == 3 }?.let { Vector3f(it[0], it[1], it[2]) }
}
