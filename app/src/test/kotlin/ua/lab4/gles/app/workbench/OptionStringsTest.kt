package ua.lab4.gles.app.workbench

import java.io.File
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.Config
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The app's strings of the options are the engine's declarations, resolved: every resource name a [ModelOption]
 * declares is a row of [OptionStrings]' table, the app's string of that name (Robolectric, in English and with
 * `uk`), and the table holds nothing else; both strings.xml files have it (read as text: Robolectric would fall
 * back to English); and each check box and radio group has the labels its option's values need.
 */
@RunWith(RobolectricTestRunner::class)
class OptionStringsTest {
    private val declared = ModelOption.ALL.flatMap { it.resourceNames }.toSet()

    @Test
    fun `every declared name is an English string`() = assertEveryNameResolves()

    @Test
    @Config(qualifiers = "uk")
    fun `every declared name is a Ukrainian string`() = assertEveryNameResolves()

    private fun assertEveryNameResolves() {
        val context = RuntimeEnvironment.getApplication()
        val strings = OptionStrings(context)
        for (name in declared) {
            assertTrue("$name has no text", strings.text(name).isNotBlank())
            assertEquals(name, context.resources.getResourceEntryName(strings.id(name)))
        }
        assertEquals("the table holds only declared names", declared, OptionStrings.names)
    }

    @Test
    fun `both languages have every declared string`() {
        for (values in listOf("values", "values-uk")) {
            val xml = File("src/main/res/$values/strings.xml").readText()
            for (name in declared) assertTrue("$values lacks $name", xml.contains("<string name=\"$name\""))
        }
    }

    @Test
    fun `a check box is a two-way option, a radio group has a label per value`() {
        for (o in ModelOption.ALL) {
            if (o.switch.checkBox) {
                assertEquals("$o", 2, o.values.size)
                assertEquals("$o", 1, o.switch.labels.size)
            } else {
                assertEquals("$o", o.values.size, o.switch.labels.size)
            }
        }
    }
}
