package ua.lab4.gles.app.workbench

import android.annotation.SuppressLint
import android.content.Context
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The app's strings of the engine's [ModelOption]s: each resource name an option declares (its switch's labels,
 * its hint lines) resolved to its string id by name, once, when this is made (with the panel or the hint, on the UI
 * thread), so that a new option's strings are its two strings.xml entries and nothing else. A declared name with no
 * string fails here at once, naming it; OptionStringsTest resolves every declared name in both languages.
 */
class OptionStrings(private val context: Context) {
    @SuppressLint("DiscouragedApi") // by name once, not per frame: the names are the engine's declarations
    private val ids: Map<String, Int> = ModelOption.ALL.flatMap { it.resourceNames }.associateWith { name ->
        context.resources.getIdentifier(name, "string", context.packageName).also {
            check(it != 0) { "no app string \"$name\" (a ModelOption declares it): add it to both strings.xml" }
        }
    }

    /** The string id of the resource [name] an option declares. */
    fun id(name: String): Int = ids[name] ?: error("\"$name\" is not a name a ModelOption declares")

    /** The text of the resource [name] an option declares, in the context's language. */
    fun text(name: String): String = context.getString(id(name))
}
