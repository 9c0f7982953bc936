package ua.lab4.gles.engine.scene

import ua.lab4.gles.engine.lighting.LightingControls

/**
 * The one encoding of a [LabSnapshot], as flat named values: `mode` (a [Mode] name), `scene.<MODE>` and
 * `probe.<MODE>` (float arrays), the workbench controls by name under `controls.<MODE>.` (`controls.PYRAMID.ka`,
 * ..., `controls.PYRAMID.reflection` = `blinn`: [SavedControls]) and `probing`; modes missing from the snapshot are
 * left out. [write] puts them into any key-value store ([Sink]: the app's Bundle), [read] gets them back ([Source]:
 * the Bundle, or a JSON object read by the screen composer and the report); [json] is the same entries as one JSON
 * object (the phone screens' spec). [read] also takes the positional float arrays under `controls.<MODE>` that the
 * app saved up to 2026-12-24 ([LegacyControls]). Reading garbage gives null (no mode), null controls for a mode (its
 * defaults, [LabSnapshot.applyTo]), or is bounded later by [LightingLab.restore].
 */
public object LabSnapshotCodec {
    public const val MODE: String = "mode"
    public const val SCENE: String = "scene."
    public const val CONTROLS: String = "controls."
    public const val PROBE: String = "probe."
    public const val PROBING: String = "probing"

    /** Where [write] puts the entries. */
    public interface Sink {
        public fun putString(key: String, value: String)

        public fun putFloat(key: String, value: Float)

        public fun putFloats(key: String, value: FloatArray)

        public fun putBoolean(key: String, value: Boolean)
    }

    /** Where [read] gets them; null for a key that is not there. */
    public interface Source {
        public fun string(key: String): String?

        public fun float(key: String): Float?

        public fun floats(key: String): FloatArray?

        public fun boolean(key: String): Boolean?
    }

    /** Writes [snapshot]'s entries into [sink] (controls that are null, which only [read] gives, are left out). */
    public fun write(snapshot: LabSnapshot, sink: Sink) {
        sink.putString(MODE, snapshot.mode.name)
        for ((mode, state) in snapshot.sceneStates) sink.putFloats(SCENE + mode.name, state)
        for ((mode, state) in snapshot.controls) state?.let { SavedControls.write(it, controlsPrefix(mode), sink) }
        for ((mode, state) in snapshot.probes) sink.putFloats(PROBE + mode.name, state)
        sink.putBoolean(PROBING, snapshot.probing)
    }

    /** The snapshot in [source], or null when it holds no known mode. */
    public fun read(source: Source): LabSnapshot? {
        val name = source.string(MODE) ?: return null
        val mode = Mode.entries.firstOrNull { it.name == name } ?: return null
        fun arrays(prefix: String) = Mode.entries.mapNotNull { m -> source.floats(prefix + m.name)?.let { m to it } }
            .toMap()
        return LabSnapshot(mode, arrays(SCENE), controls(source), arrays(PROBE), source.boolean(PROBING) ?: false)
    }

    /** Each mode's controls in [source]: today's named entries or a legacy array; null for one that does not read. */
    private fun controls(source: Source): Map<Mode, LightingControls?> = Mode.entries.mapNotNull { m ->
        val legacy = source.floats(CONTROLS + m.name)
        when {
            legacy != null -> m to LegacyControls.read(legacy)
            SavedControls.present(source, controlsPrefix(m)) -> m to SavedControls.read(source, controlsPrefix(m))
            else -> null
        }
    }.toMap()

    /** The prefix of [mode]'s named controls: `controls.<MODE>.`. */
    private fun controlsPrefix(mode: Mode) = CONTROLS + mode.name + "."

    /**
     * [snapshot] as one JSON object of the same entries, keys in [write]'s order, floats as Kotlin prints them
     * (non-finite values, which no saved state holds, become 0), one entry a line.
     */
    public fun json(snapshot: LabSnapshot): String {
        val out = StringBuilder("{")
        write(snapshot, JsonSink(out))
        return out.append("\n}").toString()
    }

    /** [json]'s sink: each entry on its own line, two spaces in, a comma before all but the first. */
    private class JsonSink(private val out: StringBuilder) : Sink {
        private fun key(key: String): StringBuilder =
            out.append(if (out.length > 1) ",\n  \"" else "\n  \"").append(key).append("\": ")

        override fun putString(key: String, value: String) {
            key(key).append(JsonText.quoted(value))
        }

        override fun putFloat(key: String, value: Float) {
            key(key).append(number(value))
        }

        override fun putFloats(key: String, value: FloatArray) {
            val o = key(key).append('[')
            value.forEachIndexed { i, x -> o.append(if (i == 0) "" else ", ").append(number(x)) }
            o.append(']')
        }

        override fun putBoolean(key: String, value: Boolean) {
            key(key).append(value)
        }
    }

    private fun number(x: Float): String = JsonText.number(x)
}
