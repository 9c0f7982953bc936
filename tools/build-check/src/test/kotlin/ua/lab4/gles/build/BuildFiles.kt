package ua.lab4.gles.build

import java.io.File
import java.util.Properties
import javax.xml.parsers.DocumentBuilderFactory
import org.tomlj.Toml
import org.tomlj.TomlParseResult
import org.w3c.dom.Element

/**
 * The two builds' files as the `Build*Test` classes read them: the Gradle files (for Android Studio, not run here)
 * and the Maven build (run here), from the project folder (`lab4.rootDir`, set by this module's pom). Maven-only
 * modules live under tools/ (these checks) and have no Gradle twin; tools/android-lint is not a module, only a pom
 * that `./lab4 lint` resolves Android Lint with.
 */
internal class BuildFiles {
    val root: File = File(System.getProperty("lab4.rootDir") ?: "../..").canonicalFile
    val toml: TomlParseResult by lazy { Toml.parse(File(root, "gradle/libs.versions.toml").toPath()) }

    /** The modules both builds have: the reactor's, less the Maven-only tools. */
    val modules: List<String> by lazy {
        pom("pom.xml").child("modules")!!.children("module").map { it.textContent.trim() }
            .filterNot { it.startsWith("tools/") }
    }

    /** The root element of the pom (or any XML file) at [path]. */
    fun pom(path: String): Element =
        DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(File(root, path)).documentElement

    /** The root pom's `<properties>`. */
    fun pomProperties(): Element = pom("pom.xml").child("properties")!!

    /** The text of a Gradle (or any) file at [path]. */
    fun gradle(path: String): String = File(root, path).readText()

    /** The properties file at [path], e.g. gradle.properties. */
    fun properties(path: String): Properties = Properties().apply { File(root, path).reader().use(::load) }
}

internal fun Element.children(name: String): List<Element> =
    (0 until childNodes.length).map { childNodes.item(it) }.filterIsInstance<Element>().filter { it.tagName == name }

internal fun Element.child(name: String): Element? = children(name).firstOrNull()

internal fun Element.descendants(name: String): List<Element> =
    getElementsByTagName(name).let { nodes -> (0 until nodes.length).map { nodes.item(it) as Element } }

internal fun Element.text(name: String): String? = child(name)?.textContent?.trim()
