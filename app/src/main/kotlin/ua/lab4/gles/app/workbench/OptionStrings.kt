package ua.lab4.gles.app.workbench

import android.content.Context
import ua.lab4.gles.R
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The app's strings of the engine's [ModelOption]s: each resource name an option declares (its switch's labels, its
 * hint lines) to its R.string id. A table, not `getIdentifier`: the release APK keeps no resource names (aapt2
 * optimize, as AGP's resource shrinking), so a look-up by name would find nothing on the phone (ApkIT fails on a
 * `getIdentifier` in the release dex). OptionStringsTest keeps the table equal to [ModelOption.ALL]'s names, each
 * the R.string of that name, in both languages; a new option adds its rows here.
 */
class OptionStrings(private val context: Context) {
    /** The string id of the resource [name] an option declares. */
    fun id(name: String): Int = IDS[name] ?: error("no app string \"$name\": add it to OptionStrings and strings.xml")

    /** The text of the resource [name] an option declares, in the context's language. */
    fun text(name: String): String = context.getString(id(name))

    companion object {
        private val IDS: Map<String, Int> = mapOf(
            "model_ambient_inside" to R.string.model_ambient_inside,
            "model_ambient_forced" to R.string.model_ambient_forced,
            "hint_ambient_outside" to R.string.hint_ambient_outside,
            "hint_ambient_forced" to R.string.hint_ambient_forced,
            "model_phong" to R.string.model_phong,
            "model_blinn" to R.string.model_blinn,
            "hint_blinn" to R.string.hint_blinn,
            "model_per_fragment" to R.string.model_per_fragment,
            "model_per_vertex" to R.string.model_per_vertex,
            "hint_per_vertex" to R.string.hint_per_vertex
        )

        /** Every resource name in the table. */
        val names: Set<String> get() = IDS.keys
    }
}
