package ua.lab4.gles.desktop.report

import java.io.File
import java.util.zip.ZipFile
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeText

/** The report's probe table: the app's readout numbers ([ProbeText]), with the language's decimal separator. */
class ProbeTableTest {
    @TempDir
    lateinit var dir: File

    private val terms = PhongTerms().apply {
        thetaDegrees = 30.04
        alphaDegrees = 12.35
        cosTheta = 0.86602
        cosAlphaPowP = 0.0123
        distance = 2.345
        attenuation = 0.4567
        normal.set(0.0, 1.0, 0.0)
    }

    private fun text(language: ReportLanguage): String {
        val file = File(dir, "probe-${language.code}.docx")
        ReportDocument.fromReference().use { doc ->
            ProbeTable.write(doc, "probe", terms, ReportTexts.of(language))
            doc.save(file)
        }
        val xml = ZipFile(file).use { z -> z.getInputStream(z.getEntry("word/document.xml")).reader().readText() }
        return Regex("<w:t[^>]*>([^<]*)</w:t>").findAll(xml).joinToString(" ") { it.groupValues[1] }
    }

    @Test
    fun `the table has the readout's decimals, F(D) with three, and the language's separator`() {
        val uk = text(ReportLanguage.UK)
        assertTrue("30,0 12,4 0,866 0,012 2,35 0,457" in uk, uk)
        assertTrue("N = (0,00; 1,00; 0,00)" in uk && "де N·L = cos θ = 0,866." in uk, uk)
        val en = text(ReportLanguage.EN)
        assertTrue(ProbeText.fields(terms).geometry.joinToString(" ") in en, en)
        assertTrue("where N·L = cos θ = 0.866." in en, en)
    }
}
