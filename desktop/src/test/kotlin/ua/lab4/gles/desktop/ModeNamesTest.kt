package ua.lab4.gles.desktop

import java.io.File
import javax.xml.parsers.DocumentBuilderFactory
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test
import org.w3c.dom.Element
import ua.lab4.gles.desktop.report.ReportLanguage
import ua.lab4.gles.desktop.report.ReportTexts
import ua.lab4.gles.engine.scene.Mode

/**
 * Each mode's name is [Mode.title], written once: the app's `mode_<mode>` string says it in both languages (values,
 * and values-uk or, with `translatable="false"`, values' own), and the report names the mode by it in both.
 */
class ModeNamesTest {
    private val res = File(File("..").canonicalFile, "app/src/main/res")

    /** name → (text, translatable) of [file]'s strings. */
    private fun strings(file: File): Map<String, Pair<String, Boolean>> {
        val nodes = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(file).getElementsByTagName("string")
        return (0 until nodes.length).map { nodes.item(it) as Element }
            .associate { it.getAttribute("name") to (it.textContent to (it.getAttribute("translatable") != "false")) }
    }

    @Test
    fun `the app's strings name every mode by its title in both languages`() {
        val en = strings(File(res, "values/strings.xml"))
        val uk = strings(File(res, "values-uk/strings.xml"))
        for (mode in Mode.entries) {
            val name = "mode_${mode.name.lowercase()}"
            val (text, translatable) = en[name] ?: error("values/strings.xml has no $name")
            assertEquals(mode.title, text, "values: $name")
            val ukText = uk[name]?.first ?: text.takeUnless { translatable }
            assertEquals(mode.title, ukText, "values-uk: $name (or translatable=\"false\" in values)")
        }
    }

    @Test
    fun `the report names every mode by its title in both languages`() {
        for (language in ReportLanguage.entries) {
            val modes = ReportTexts.of(language).modes
            assertEquals(Mode.entries.toSet(), modes.keys, "$language")
            for (mode in Mode.entries) assertEquals(mode.title, modes.getValue(mode).substringBefore(" ("), "$language")
        }
        assertEquals("Nine Cubes (дев’ять кубів)", ReportTexts.of(ReportLanguage.UK).modes[Mode.NINE_CUBES])
    }
}
