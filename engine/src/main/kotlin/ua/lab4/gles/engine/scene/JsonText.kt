package ua.lab4.gles.engine.scene

import java.util.Locale

/**
 * How the engine's hand-written JSON (a phone screen's [ScreenRecord], its [LabSnapshotCodec.json] snapshot, the
 * device check's JSON) writes a string and a float: one home, so every file a reader meets quotes and prints alike.
 */
internal object JsonText {
    /** [s] as a JSON string (quotes, backslashes and control characters escaped); null as null. */
    fun quoted(s: String?): String = if (s == null) {
        "null"
    } else {
        buildString {
            append('"')
            for (ch in s) {
                when {
                    ch == '"' || ch == '\\' -> append('\\').append(ch)
                    ch == '\n' -> append("\\n")
                    ch < ' ' -> append(String.format(Locale.ROOT, "\\u%04x", ch.code))
                    else -> append(ch)
                }
            }
            append('"')
        }
    }

    /** [x] as Kotlin prints it (the exponent's `e` in lower case); a non-finite value, which JSON cannot hold, as 0. */
    fun number(x: Float): String = if (x.isFinite()) x.toString().lowercase(Locale.ROOT) else "0.0"
}
